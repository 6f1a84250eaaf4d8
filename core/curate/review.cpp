#include "core/curate/review.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>
#include <unordered_map>

#include "core/eval/detection_recall.h"
#include "core/curate/vocabulary_axioms.h"
#include "core/ontology/reasoner.h"
#include "core/ontology/scene_binding.h"
#include "core/util/text.h"

namespace ogsgg {

const char* findingKindName(FindingKind kind) {
  switch (kind) {
    case FindingKind::WrongPredicate: return "wrong-predicate";
    case FindingKind::Reversed: return "reversed";
    case FindingKind::Violation: return "violation";
    case FindingKind::Missing: return "missing";
    case FindingKind::ExpectedMissing: return "expected-missing";
    case FindingKind::DuplicateBox: return "duplicate-box";
    case FindingKind::BoxClass: return "box-class";
  }
  return "?";
}

Result<FindingKind> parseFindingKind(const std::string& name) {
  for (FindingKind k : kAllFindingKinds)
    if (name == findingKindName(k)) return k;
  return makeError("unknown finding kind \"" + printable(name, 40) +
                   "\" (wrong-predicate, reversed, violation, missing, expected-missing, duplicate-box, box-class)");
}

const char* fixKindName(FindingFix::Kind kind) {
  switch (kind) {
    case FindingFix::Kind::None: return "none";
    case FindingFix::Kind::SetPredicate: return "set-predicate";
    case FindingFix::Kind::Reverse: return "reverse";
    case FindingFix::Kind::AddTriplet: return "add-triplet";
    case FindingFix::Kind::DeleteObject: return "delete-object";
    case FindingFix::Kind::SetClass: return "set-class";
  }
  return "?";
}

namespace {

double logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

std::string number(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

using Key = std::tuple<int, int, int>;  // (s, p, o) in the dataset's ids

// What the review knows of the ontology, over the dataset's ids.
struct ReviewContext {
  const Dataset& ds;
  const Ontology& onto;
  VocabularyAxioms axioms;
  const SceneBinding& binding;
  Reasoner reasoner;
  // expected-missing: per dataset class, its ∃-like restrictions (stating class, restriction) and, per restriction,
  // the dataset predicates that state it forward (q ⊑ p) and backward (q ⊑ inverse of p, or p reversed).
  struct Expected {
    int cls;
    const ClassRestriction* r;
    std::vector<int> forward, backward;
  };
  std::vector<std::vector<Expected>> expected;

  ReviewContext(const Dataset& d, const Ontology& o, Semantics semantics)
      : ds(d),
        onto(o),
        axioms(o, d.classes, d.predicates, semantics),
        binding(axioms.binding),
        reasoner(o, binding, semantics) {
    const int P = ds.predicates.size();
    expected.resize(static_cast<size_t>(ds.classes.size()));
    for (int c = 0; c < ds.classes.size(); ++c) {
      const int k = binding.ontologyClass(c);
      if (k < 0) continue;
      for (const auto& [stating, r] : onto.restrictionsOf(k)) {
        if (!isExpectedRelation(*r) || r->kind == ClassRestriction::Kind::HasValue) continue;
        Expected e{stating, r, {}, {}};
        for (int q = 0; q < P; ++q) {
          const int qp = binding.ontologyProperty(q);
          if (qp < 0) continue;
          const bool sub = isSubProperty(qp, r->property);
          bool subOfInverse = false;
          for (int inv : onto.property(r->property).inverses) subOfInverse = subOfInverse || isSubProperty(qp, inv);
          const bool sym = onto.property(r->property).has(Characteristic::Symmetric) && sub;
          if ((r->inverse ? subOfInverse : sub) || sym) e.forward.push_back(q);
          if ((r->inverse ? sub : subOfInverse) || sym) e.backward.push_back(q);
        }
        if (!e.forward.empty() || !e.backward.empty()) expected[static_cast<size_t>(c)].push_back(std::move(e));
      }
    }
  }

  bool isSubProperty(int q, int p) const {
    std::vector<int> todo{q};
    std::set<int> seen;
    while (!todo.empty()) {
      const int x = todo.back();
      todo.pop_back();
      if (x == p) return true;
      if (!seen.insert(x).second) continue;
      for (int sup : onto.property(x).superProperties) todo.push_back(sup);
    }
    return false;
  }

  bool allowed(int cs, int co, int p) const { return axioms.allowed(cs, co, p); }
};

// An unannotated triplet the model ranks high, before the dataset-wide calibration.
struct MissingCandidate {
  Triplet t;
  float raw;
};

struct ImageResult {
  std::vector<Finding> findings;
  std::vector<MissingCandidate> missing;    // the image's best, raw
  std::vector<float> annotatedScores;        // the model's raw scores of its annotated triplets
  std::vector<std::pair<float, float>> readOtherwise;  // per wrong-predicate / reversed finding, in order: (annotated, alternative) raw
  std::vector<std::pair<Finding, float>> expectedMissing;  // with the best candidate's raw score (NaN: none)
};

ImageResult reviewImage(const ReviewContext& cx, size_t index, const ScoreTable* T, const SceneGraph* proposed, const Vocabulary* proposalClasses,
                        const ReviewOptions& opt) {
  ImageResult out;
  const SceneGraph& g = cx.ds.images[index];
  const int n = static_cast<int>(g.objects.size()), P = cx.ds.predicates.size();
  auto name = [&](int k) { return objectLabel(cx.ds.classes, g, k); };
  auto pred = [&](int p) { return cx.ds.predicates.name(p); };
  auto cls = [&](int k) { return g.objects[static_cast<size_t>(k)].cls; };
  auto said = [&](const Triplet& t) { return name(t.s) + " " + pred(t.p) + " " + name(t.o); };
  const SceneGraph closed = cx.reasoner.closure(g);
  std::set<Key> closure;
  for (const Triplet& t : closed.triplets) closure.insert({t.s, t.p, t.o});
  std::set<Key> suggested;  // triplets a wrong-predicate / reversed finding proposes: not also "missing"

  // Violations: the reasoner's, certain.
  for (const Violation& v : cx.reasoner.violations(g)) {
    Finding f{FindingKind::Violation, index, v.objects, std::nullopt, 1.0, v.axiom + ": " + v.explanation, {}};
    for (const Fact& fact : v.facts)
      if (fact.asserted && fact.property >= 0 && cx.binding.predicateOf[static_cast<size_t>(fact.property)] >= 0) {
        f.triplet = Triplet{fact.s, cx.binding.predicateOf[static_cast<size_t>(fact.property)], fact.o};
        break;
      }
    out.findings.push_back(std::move(f));
  }

  // Annotated triplets the model reads otherwise: another predicate, or the pair the other way round.
  if (T && n >= 2) {
    for (const Triplet& t : g.triplets) {
      if (t.s == t.o) continue;
      // A statement's score: the mean of the model's scores of its forms, (s, p, o) and (o, inverse of p, s) (for a
      // symmetric p, (o, p, s)): two views of one fact, less noisy than either (docs/curation.md).
      auto stated = [&](int s, int p, int o) {
        float sum = 0;
        int count = 0;
        if (cx.allowed(cls(s), cls(o), p))
          if (const float v = T->score(s, o, p); std::isfinite(v)) sum += v, ++count;
        const int ip = cx.axioms.restated(p);
        if (ip >= 0 && cx.allowed(cls(o), cls(s), ip))
          if (const float v = T->score(o, s, ip); std::isfinite(v)) sum += v, ++count;
        return count ? sum / static_cast<float>(count) : NAN;
      };
      const float raw = T->score(t.s, t.o, t.p);
      if (!std::isfinite(raw)) continue;
      out.annotatedScores.push_back(raw);
      const float a = stated(t.s, t.p, t.o);
      const int inv = cx.axioms.inverse[static_cast<size_t>(t.p)];
      int bestQ = -1;
      float b = -INFINITY;
      for (int q = 0; q < P; ++q) {
        if (q == t.p || q == inv || !cx.allowed(cls(t.s), cls(t.o), q) || closure.count({t.s, q, t.o})) continue;
        const float v = stated(t.s, q, t.o);
        if (std::isfinite(v) && v > b) b = v, bestQ = q;
      }
      float r = -INFINITY;
      std::string rWhy;
      if (!cx.axioms.symmetric[static_cast<size_t>(t.p)] && cx.allowed(cls(t.o), cls(t.s), t.p) && !closure.count({t.o, t.p, t.s})) {
        if (const float v = stated(t.o, t.p, t.s); std::isfinite(v)) r = v, rWhy = name(t.o) + " " + pred(t.p) + " " + name(t.s);
      }
      const double wrongScore = bestQ >= 0 && b > a ? logistic(b - a) : 0, reversedScore = r > a ? logistic(r - a) : 0;
      if (wrongScore > 0 && wrongScore >= reversedScore) {
        const Triplet fixed{t.s, bestQ, t.o};
        suggested.insert({fixed.s, fixed.p, fixed.o});
        out.readOtherwise.push_back({raw, b});
        out.findings.push_back({FindingKind::WrongPredicate, index, {t.s, t.o}, t, wrongScore,
                                "the model ranks " + pred(bestQ) + " (" + number(b) + ") above the annotated " + pred(t.p) + " (" + number(a) + ")",
                                {FindingFix::Kind::SetPredicate, fixed, -1, {}}});
      } else if (reversedScore > 0) {
        const Triplet fixed{t.o, t.p, t.s};
        suggested.insert({fixed.s, fixed.p, fixed.o});
        if (inv >= 0) suggested.insert({t.s, inv, t.o});
        out.readOtherwise.push_back({raw, r});
        out.findings.push_back({FindingKind::Reversed, index, {t.s, t.o}, t, reversedScore,
                                "the model prefers " + rWhy + " (" + number(r) + ") to " + said(t) + " (" + number(a) + ")",
                                {FindingFix::Kind::Reverse, fixed, -1, {}}});
      }
    }
    // Missing: allowed triplets neither stated nor implied, the image's best by the model.
    std::vector<MissingCandidate> candidates;
    for (int s = 0; s < n; ++s)
      for (int o = 0; o < n; ++o) {
        if (s == o) continue;
        for (int q = 0; q < P; ++q) {
          if (!cx.allowed(cls(s), cls(o), q) || closure.count({s, q, o}) || suggested.count({s, q, o})) continue;
          // Stating it the other way round (inverse, symmetric) is the same triplet: only its better form is proposed.
          const int iq = cx.axioms.restated(q);
          const float v = T->score(s, o, q);
          if (!std::isfinite(v)) continue;
          if (iq >= 0) {
            if (closure.count({o, iq, s}) || suggested.count({o, iq, s})) continue;
            const float w = T->score(o, s, iq);
            if (std::isfinite(w) && cx.allowed(cls(o), cls(s), iq) && (w > v || (w == v && std::make_tuple(o, iq, s) < std::make_tuple(s, q, o))))
              continue;
          }
          candidates.push_back({{s, q, o}, v});
        }
      }
    const size_t keep = opt.missingPerImage > 0 ? std::min(candidates.size(), static_cast<size_t>(opt.missingPerImage)) : candidates.size();
    std::partial_sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(keep), candidates.end(),
                      [](const MissingCandidate& x, const MissingCandidate& y) {
                        return x.raw != y.raw ? x.raw > y.raw : std::make_tuple(x.t.s, x.t.p, x.t.o) < std::make_tuple(y.t.s, y.t.p, y.t.o);
                      });
    candidates.resize(keep);
    out.missing = std::move(candidates);
  }

  // Expected relations (∃, ≥ n, = n): a member with none of them in the closure.
  for (int k = 0; k < n; ++k) {
    if (cls(k) < 0 || cls(k) >= static_cast<int>(cx.expected.size())) continue;
    for (const ReviewContext::Expected& e : cx.expected[static_cast<size_t>(cls(k))]) {
      auto admits = [&](int other) {
        const int oc = cx.binding.ontologyClass(cls(other));
        return e.r->filler < 0 || (oc >= 0 && cx.onto.satisfies(oc, e.r->filler));
      };
      bool met = false;
      for (const Triplet& t : closed.triplets) {
        if (t.s == k && std::find(e.forward.begin(), e.forward.end(), t.p) != e.forward.end() && admits(t.o)) met = true;
        if (t.o == k && std::find(e.backward.begin(), e.backward.end(), t.p) != e.backward.end() && admits(t.s)) met = true;
        if (met) break;
      }
      if (met) continue;
      const ClassRestriction& r = *e.r;
      Finding f{FindingKind::ExpectedMissing, index, {k}, std::nullopt, 0.5,
                name(k) + " has no " + cx.onto.describe(r) + " (" + cx.onto.cls(e.cls).label + ", " + r.file + ":" + std::to_string(r.line) + ")",
                {}};
      float best = NAN;
      if (T && n >= 2)
        for (int other = 0; other < n; ++other) {
          if (other == k || !admits(other)) continue;
          for (int q : e.forward)
            if (cx.allowed(cls(k), cls(other), q))
              if (const float v = T->score(k, other, q); std::isfinite(v) && !(v <= best)) best = v, f.triplet = Triplet{k, q, other};
          for (int q : e.backward)
            if (cx.allowed(cls(other), cls(k), q))
              if (const float v = T->score(other, k, q); std::isfinite(v) && !(v <= best)) best = v, f.triplet = Triplet{other, q, k};
        }
      if (f.triplet) {
        f.objects = {f.triplet->s, f.triplet->o};
        f.fix = {FindingFix::Kind::AddTriplet, *f.triplet, -1, {}};
        f.evidence += "; the model's best: " + said(*f.triplet);
      }
      out.expectedMissing.push_back({std::move(f), best});
    }
  }

  // The same box twice: same class, near-total overlap. The one with fewer triplets (else the later) goes.
  std::vector<int> degree(static_cast<size_t>(n), 0);
  for (const Triplet& t : g.triplets) ++degree[static_cast<size_t>(t.s)], ++degree[static_cast<size_t>(t.o)];
  for (int j = 0; j < n; ++j)
    for (int k = j + 1; k < n; ++k) {
      if (cls(j) != cls(k)) continue;
      const double iou = intersectionOverUnion(g.objects[static_cast<size_t>(j)].box, g.objects[static_cast<size_t>(k)].box);
      if (iou < opt.duplicateIou) continue;
      const int drop = degree[static_cast<size_t>(j)] < degree[static_cast<size_t>(k)] ? j : k;
      out.findings.push_back({FindingKind::DuplicateBox, index, {j, k}, std::nullopt, iou,
                              name(j) + " and " + name(k) + " overlap with IoU " + number(iou) + "; " + name(drop) + " has " +
                                  std::to_string(degree[static_cast<size_t>(drop)]) + " triplets",
                              {FindingFix::Kind::DeleteObject, {-1, -1, -1}, drop, {}}});
    }

  // A detector that sees another class in an annotated box.
  if (proposed)
    for (int k = 0; k < n; ++k) {
      const SceneObject* best = nullptr;
      double bestIou = 0;
      for (const SceneObject& p : proposed->objects) {
        const double iou = intersectionOverUnion(g.objects[static_cast<size_t>(k)].box, p.box);
        if (iou > bestIou) bestIou = iou, best = &p;
      }
      if (!best || bestIou < opt.boxClassIou) continue;
      const float confidence = best->score.value_or(1.f);
      const std::string theirs = best->cls >= 0 && best->cls < proposalClasses->size() ? proposalClasses->name(best->cls) : std::string("?");
      if (confidence < opt.boxClassMinScore || matchKey(theirs) == matchKey(cx.ds.classes.name(cls(k)))) continue;  // unsure, or it agrees
      out.findings.push_back({FindingKind::BoxClass, index, {k}, std::nullopt, confidence * bestIou,
                              "the detector sees a " + theirs + " (" + number(confidence) + ", IoU " + number(bestIou) + ") in " + name(k),
                              {FindingFix::Kind::SetClass, {-1, -1, -1}, k, theirs}});
    }
  return out;
}

}  // namespace

Result<ReviewReport> reviewDataset(const Dataset& ds, const Ontology& ontology, const ScoreSet* scores, const Dataset* proposals,
                                   const ReviewOptions& options) {
  if (scores)
    for (const SceneGraph& g : ds.images) {
      if (g.objects.size() < 2) continue;
      auto it = scores->images.find(g.id);
      if (it == scores->images.end() || it->second.objects() != static_cast<int>(g.objects.size()) ||
          it->second.predicates() != ds.predicates.size())
        return makeError("image " + printable(g.id, 80) + ": no score table of " + std::to_string(g.objects.size()) + " objects x " +
                         std::to_string(ds.predicates.size()) + " predicates");
    }
  const ReviewContext cx(ds, ontology, options.semantics);
  std::unordered_map<std::string, const SceneGraph*> proposedById;
  if (proposals)
    for (const SceneGraph& g : proposals->images) proposedById.emplace(g.id, &g);
  std::vector<ImageResult> results(ds.images.size());
  const bool finished = parallelFor(ds.images.size(), options.run, [&](size_t i) {
    const SceneGraph& g = ds.images[i];
    const ScoreTable* T = nullptr;
    if (scores && g.objects.size() >= 2) T = &scores->images.at(g.id);
    auto p = proposedById.find(g.id);
    results[i] = reviewImage(cx, i, T, p == proposedById.end() ? nullptr : p->second, proposals ? &proposals->classes : nullptr, options);
  });
  if (!finished) return cancelledError("review");
  // The model's raw scores mean little alone: a candidate's score is the share of the dataset's annotated triplets
  // that the model scores below it (an annotated triplet is what "related" looks like to this model).
  std::vector<float> annotated;
  for (const ImageResult& r : results) annotated.insert(annotated.end(), r.annotatedScores.begin(), r.annotatedScores.end());
  std::sort(annotated.begin(), annotated.end());
  auto shareBelow = [&](float v) {
    if (annotated.empty()) return 0.0;
    return static_cast<double>(std::lower_bound(annotated.begin(), annotated.end(), v) - annotated.begin()) / static_cast<double>(annotated.size());
  };
  ReviewReport report;
  report.withModel = scores != nullptr;
  report.withProposals = proposals != nullptr;
  for (ImageResult& r : results) {
    // An annotated triplet the model scores high among the annotated ones is probably right even where it ranks
    // another predicate (or direction) higher: a pair can hold several relations. The finding's score is the margin's
    // logistic times the share of annotated triplets scoring above this one (docs/curation.md, measured).
    size_t other = 0;
    for (Finding& f : r.findings) {
      if (f.kind == FindingKind::WrongPredicate || f.kind == FindingKind::Reversed) f.score *= 1 - shareBelow(r.readOtherwise[other++].first);
      report.findings.push_back(std::move(f));
    }
    for (const MissingCandidate& m : r.missing) {
      const double score = shareBelow(m.raw);
      if (score < options.missingMinScore || score <= 0) continue;
      const SceneGraph& g = ds.images[&r - results.data()];
      char pct[16];
      std::snprintf(pct, sizeof pct, "%.0f", 100 * score);
      report.findings.push_back({FindingKind::Missing, static_cast<size_t>(&r - results.data()), {m.t.s, m.t.o}, m.t, score,
                                 objectLabel(ds.classes, g, m.t.s) + " " + ds.predicates.name(m.t.p) + " " + objectLabel(ds.classes, g, m.t.o) +
                                     " is not annotated; the model scores it " + number(m.raw) + ", above " + pct + " % of the annotated triplets",
                                 {FindingFix::Kind::AddTriplet, m.t, -1, {}}});
    }
    for (auto& [f, best] : r.expectedMissing) {
      if (std::isfinite(best)) f.score = std::max(0.05, shareBelow(best));
      report.findings.push_back(std::move(f));
    }
  }
  std::sort(report.findings.begin(), report.findings.end(), [](const Finding& a, const Finding& b) {
    if (a.score != b.score) return a.score > b.score;
    if (a.image != b.image) return a.image < b.image;
    if (a.kind != b.kind) return a.kind < b.kind;
    return a.objects < b.objects;
  });
  poolImageScores(report, ds.images.size());
  return report;
}

void poolImageScores(ReviewReport& report, size_t imageCount) {
  std::vector<double> keep(imageCount, 1.0);
  std::vector<size_t> count(imageCount, 0);
  for (const Finding& f : report.findings) {
    keep[f.image] *= 1.0 - std::clamp(f.score, 0.0, 1.0);
    ++count[f.image];
  }
  report.images.clear();
  for (size_t i = 0; i < imageCount; ++i) report.images.push_back({i, 1.0 - keep[i], count[i]});
  std::stable_sort(report.images.begin(), report.images.end(), [](const ImageReview& a, const ImageReview& b) { return a.score > b.score; });
}

std::vector<const Finding*> findingsOf(const ReviewReport& report, size_t image) {
  std::vector<const Finding*> out;
  for (const Finding& f : report.findings)
    if (f.image == image) out.push_back(&f);
  return out;
}

}  // namespace ogsgg
