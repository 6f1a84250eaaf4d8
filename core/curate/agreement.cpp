#include "core/curate/agreement.h"

#include <algorithm>
#include <map>

#include "core/curate/annotator_groups.h"
#include "core/curate/reliability.h"

namespace ogsgg {

namespace {

/** One image's part of the report, made on its own (images run in parallel) and added in image order. */
struct ImagePart {
  std::vector<PairCounts> pairs;  // per annotator pair (a < b), empty counts where not both annotated it
  std::vector<bool> both;         // per annotator pair: both annotated it
  Coincidences literal, implied, graded;  // values: 0 / 1 (stated or not); graded: a predicate, or P for none
  std::vector<Coincidences> perPredicate; // implied, binary
  // Units nobody states, counted not listed: per number of coders judging them, and per predicate.
  std::map<int, double> silent;
  std::map<std::pair<int, int>, double> silentOf;  // (coders, predicate) -> units
  std::vector<std::vector<int>> fleiss;            // class counts of the groups every annotator drew (all annotated it)
  size_t units = 0;
  ImageAgreement summary;
};

size_t pairIndex(size_t a, size_t b, size_t K) { return a * K - a * (a + 1) / 2 + (b - a - 1); }

ImagePart measureImage(const JointAnnotations& j, size_t image, const PredicateAxioms& axioms, const AgreementOptions& o) {
  const size_t K = j.names.size(), P = static_cast<size_t>(j.predicates.size());
  const std::vector<const SceneGraph*>& by = j.byImage[image];
  ImagePart part;
  part.summary.image = j.imageIds[image];
  part.pairs.resize(K * (K - 1) / 2);
  part.both.assign(K * (K - 1) / 2, false);
  std::vector<size_t> present;
  for (size_t k = 0; k < K; ++k)
    if (by[k]) present.push_back(k);
  part.summary.annotators = static_cast<int>(present.size());
  if (present.size() < 2) return part;
  double boxF1 = 0, tripletF1 = 0;
  size_t n = 0;
  for (size_t x = 0; x < present.size(); ++x)
    for (size_t y = x + 1; y < present.size(); ++y) {
      const size_t at = pairIndex(present[x], present[y], K);
      part.pairs[at] = comparePair(*by[present[x]], *by[present[y]], axioms, o.iou, o.classAware);
      part.both[at] = true;
      boxF1 += part.pairs[at].boxF1();
      tripletF1 += part.pairs[at].tripletF1(true);
      ++n;
    }
  part.summary.boxF1 = boxF1 / static_cast<double>(n);
  part.summary.tripletF1 = tripletF1 / static_cast<double>(n);
  part.summary.score = (part.summary.boxF1 + part.summary.tripletF1) / 2;

  // Groups of the same thing across the image's annotators, and each one's statements on them.
  std::vector<const SceneGraph*> images;
  for (size_t k : present) images.push_back(by[k]);
  const ObjectGroups groups = groupObjects(images, o.iou, o.classAware);
  std::vector<Statements> literal, implied;
  for (size_t i = 0; i < present.size(); ++i) {
    literal.push_back(groupStatements(groups, i, *images[i]));
    implied.push_back(axioms.close(literal.back()));
  }
  auto has = [&](size_t i, size_t g) { return groups.member[g][i] >= 0; };
  for (size_t g = 0; g < groups.member.size(); ++g) {
    // A box not every annotator drew, or one they gave different classes.
    bool differs = groups.members(g) < present.size();
    int cls = -1;
    for (size_t i = 0; i < present.size() && !differs; ++i) {
      const int c = images[i]->objects[static_cast<size_t>(groups.member[g][i])].cls;
      differs = cls >= 0 && c != cls;
      cls = c;
    }
    part.summary.differences += differs;
  }
  // Differences: a triplet someone states that another annotator with both boxes does not (implied-aware).
  Statements stated;
  for (const Statements& l : literal) stated.insert(l.begin(), l.end());
  for (const Triplet& u : stated) {
    bool differ = false;
    for (size_t i = 0; i < present.size(); ++i)
      if (has(i, static_cast<size_t>(u.s)) && has(i, static_cast<size_t>(u.o)) && !implied[i].count(u)) differ = true;
    part.summary.differences += differ;
  }
  // Candidate units: every (subject group, object group, predicate) that C allows for the groups' classes (their first
  // member's) or that someone states, judged by the annotators who drew both boxes.
  auto classOf = [&](size_t g) {
    for (size_t i = 0; i < present.size(); ++i)
      if (const int obj = groups.member[g][i]; obj >= 0) return images[i]->objects[static_cast<size_t>(obj)].cls;
    return -1;
  };
  part.perPredicate.resize(P);
  std::vector<size_t> judges;
  std::vector<int> lit, imp, grad;
  const size_t G = groups.member.size();
  for (size_t S = 0; S < G; ++S)
    for (size_t O = 0; O < G; ++O) {
      if (S == O) continue;
      judges.clear();
      for (size_t i = 0; i < present.size(); ++i)
        if (has(i, S) && has(i, O)) judges.push_back(i);
      if (judges.size() < 2) continue;
      const int m = static_cast<int>(judges.size()), cs = classOf(S), co = classOf(O);
      // What each judge states (implied-aware) for the pair.
      std::vector<std::vector<int>> says(judges.size());
      bool anyone = false;
      for (size_t x = 0; x < judges.size(); ++x) {
        const Statements& st = implied[judges[x]];
        for (auto it = st.lower_bound({static_cast<int>(S), -1, -1}); it != st.end() && it->s == static_cast<int>(S); ++it)
          if (it->o == static_cast<int>(O)) says[x].push_back(it->p);
        anyone = anyone || !says[x].empty();
      }
      for (int p = 0; p < static_cast<int>(P); ++p) {
        const Triplet u{static_cast<int>(S), p, static_cast<int>(O)};
        bool statedHere = false;
        if (anyone)
          for (const auto& v : says) statedHere = statedHere || std::find(v.begin(), v.end(), p) != v.end();
        if (!statedHere && !axioms.candidate(cs, co, p)) continue;
        part.units += 1;
        if (!anyone) {  // nobody says anything of the pair: counted, not listed
          part.silent[m] += 1;
          part.silentOf[{m, p}] += 1;
          continue;
        }
        lit.clear(), imp.clear(), grad.clear();
        for (size_t x = 0; x < judges.size(); ++x) {
          const size_t i = judges[x];
          lit.push_back(literal[i].count(u) ? 1 : 0);
          const bool says_p = std::find(says[x].begin(), says[x].end(), p) != says[x].end();
          imp.push_back(says_p ? 1 : 0);
          // Graded: the unit's predicate when stated, else the judge's related one (a sub- or super-property), else none.
          int value = static_cast<int>(P);
          if (says_p) value = p;
          else
            for (int q : says[x])
              if (axioms.distance(p, q) < 1 && (value == static_cast<int>(P) || q < value)) value = q;
          grad.push_back(value);
        }
        part.literal.addUnit(lit);
        part.implied.addUnit(imp);
        part.graded.addUnit(grad);
        part.perPredicate[static_cast<size_t>(p)].addUnit(imp);
      }
    }
  if (present.size() == K)
    for (size_t g = 0; g < groups.member.size(); ++g) {
      if (groups.members(g) < K) continue;
      std::vector<int> counts(static_cast<size_t>(j.classes.size()), 0);
      for (size_t i = 0; i < K; ++i) ++counts[static_cast<size_t>(images[i]->objects[static_cast<size_t>(groups.member[g][i])].cls)];
      part.fleiss.push_back(std::move(counts));
    }
  return part;
}

}  // namespace

const char* mergePolicyName(MergePolicy p) {
  switch (p) {
    case MergePolicy::Majority: return "majority";
    case MergePolicy::Union: return "union";
    case MergePolicy::Intersection: return "intersection";
  }
  return "";
}

Result<MergePolicy> parseMergePolicy(const std::string& name) {
  for (MergePolicy p : {MergePolicy::Majority, MergePolicy::Union, MergePolicy::Intersection})
    if (name == mergePolicyName(p)) return p;
  return makeError("unknown merge policy \"" + name + "\" (majority, union or intersection)");
}

Result<AgreementReport> measureAgreement(const std::vector<AnnotatorDataset>& annotators, const Ontology& ontology, const AgreementOptions& options) {
  auto joined = joinAnnotations(annotators);
  if (!joined) return joined.error();
  const JointAnnotations& j = *joined;
  const size_t K = j.names.size(), P = static_cast<size_t>(j.predicates.size());
  const PredicateAxioms axioms(ontology, j.classes, j.predicates, options.semantics);
  std::vector<ImagePart> parts(j.imageIds.size());
  if (!parallelFor(parts.size(), options.run, [&](size_t i) { parts[i] = measureImage(j, i, axioms, options); }))
    return cancelledError("agreement");

  AgreementReport r;
  r.annotators = j.names;
  r.iou = options.iou;
  r.classAware = options.classAware;
  std::vector<PairCounts> pairs(K * (K - 1) / 2);
  std::vector<size_t> pairImages(pairs.size(), 0);
  Coincidences literal, implied, graded;
  std::vector<Coincidences> byPredicate(P);
  std::map<int, double> silent;
  std::map<std::pair<int, int>, double> silentOf;
  std::vector<std::vector<int>> fleiss;
  for (ImagePart& part : parts) {
    if (part.summary.annotators < 2) {
      ++r.single;
      continue;
    }
    ++r.images;
    for (size_t p = 0; p < pairs.size(); ++p)
      if (part.both[p]) pairs[p].add(part.pairs[p]), ++pairImages[p];
    literal.add(part.literal), implied.add(part.implied), graded.add(part.graded);
    for (size_t p = 0; p < part.perPredicate.size(); ++p) byPredicate[p].add(part.perPredicate[p]);
    for (const auto& [m, n] : part.silent) silent[m] += n;
    for (const auto& [mp, n] : part.silentOf) silentOf[mp] += n;
    r.units += part.units;
    std::move(part.fleiss.begin(), part.fleiss.end(), std::back_inserter(fleiss));
    r.perImage.push_back(part.summary);
  }
  if (r.images == 0)
    return makeError("no image is annotated by two of the " + std::to_string(K) + " annotators (" + std::to_string(r.single) +
                     " images, each by one only): there is nothing to compare — are they annotations of the same images (the same ids)?");
  for (size_t a = 0; a < K; ++a)
    for (size_t b = a + 1; b < K; ++b) {
      const PairCounts& c = pairs[pairIndex(a, b, K)];
      PairAgreement x;
      x.a = static_cast<int>(a), x.b = static_cast<int>(b);
      x.images = pairImages[pairIndex(a, b, K)];
      x.boxesA = c.boxesA, x.boxesB = c.boxesB, x.matched = c.matched;
      x.boxF1 = c.boxF1();
      x.meanIou = c.matched ? c.iouSum / static_cast<double>(c.matched) : 0;
      x.classKappa = cohenKappa(c.classes);
      x.tripletsA = c.tripletsA, x.tripletsB = c.tripletsB;
      x.agreedA = c.agreedA, x.agreedB = c.agreedB, x.impliedAgreedA = c.impliedA, x.impliedAgreedB = c.impliedB;
      x.tripletF1 = c.tripletF1(false);
      x.impliedTripletF1 = c.tripletF1(true);
      r.pairs.push_back(x);
    }
  if (K == 2) {
    r.classKappaName = "Cohen";
    r.classKappa = r.pairs[0].classKappa;
    r.classKappaItems = pairs[0].classes.size();
  } else {
    r.classKappaName = "Fleiss";
    r.classKappa = fleissKappa(fleiss).value_or(1.0);
    r.classKappaItems = fleiss.size();
  }
  for (const auto& [m, n] : silent) {
    literal.addIdentical(0, m, n), implied.addIdentical(0, m, n);
    graded.addIdentical(static_cast<int>(P), m, n);
  }
  for (const auto& [mp, n] : silentOf) byPredicate[static_cast<size_t>(mp.second)].addIdentical(0, mp.first, n);
  r.alpha = literal.alpha().alpha;
  r.impliedAlpha = implied.alpha().alpha;
  r.gradedAlpha = graded.alpha([&](int c, int k) {
    if (c == k) return 0.0;
    if (c == static_cast<int>(P) || k == static_cast<int>(P)) return 1.0;
    return axioms.distance(c, k);
  }).alpha;
  for (size_t p = 0; p < P; ++p) {
    PredicateAgreement x;
    x.predicate = j.predicates.name(static_cast<int>(p));
    const Alpha a = byPredicate[p].alpha();
    x.units = a.units;
    x.alpha = a.alpha;
    x.stated.assign(K, 0);
    for (size_t k = 0; k < K; ++k)
      for (const SceneGraph& g : j.datasets[k].images)
        for (const Triplet& t : g.triplets) x.stated[k] += t.p == static_cast<int>(p);
    r.perPredicate.push_back(std::move(x));
  }
  // Each annotator against the majority merge of all.
  auto merged = mergeJoined(j, axioms, MergePolicy::Majority, options);
  if (!merged) return merged.error();
  std::map<std::string, const SceneGraph*> consensus;  // the images at least two annotated
  for (const SceneGraph& g : merged->merged.images) consensus.emplace(g.id, &g);
  for (size_t i = 0; i < parts.size(); ++i)
    if (parts[i].summary.annotators < 2) consensus.erase(j.imageIds[i]);
  for (size_t k = 0; k < K; ++k) {
    AnnotatorRating rating;
    rating.annotator = j.names[k];
    const std::vector<SceneGraph>& own = j.datasets[k].images;
    std::vector<PairCounts> counts(own.size());
    std::vector<char> rated(own.size(), 0);  // not vector<bool>: written from several threads
    parallelFor(own.size(), {options.run.threads, {}}, [&](size_t i) {
      auto it = consensus.find(own[i].id);
      if (it == consensus.end()) return;
      counts[i] = comparePair(*it->second, own[i], axioms, options.iou, options.classAware);
      rated[i] = 1;
    });
    PairCounts c;
    for (size_t i = 0; i < own.size(); ++i) {
      if (!rated[i]) continue;
      ++rating.images;
      rating.boxes += own[i].objects.size();
      rating.triplets += own[i].triplets.size();
      c.add(counts[i]);
    }
    rating.boxF1 = c.boxF1();
    rating.tripletF1 = c.tripletF1(true);
    r.perAnnotator.push_back(rating);
  }
  return r;
}

}  // namespace ogsgg
