#include "core/curate/review_scoring.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

#include "core/curate/vocabulary_axioms.h"
#include "core/ontology/reasoner.h"

namespace ogsgg {

namespace {

using Key = std::tuple<std::string, int, int, int>;  // (image, s, p, o)

// Average precision of a ranked list of hits (true: the finding matched an error not matched before) over `errors`.
double averagePrecision(const std::vector<bool>& hits, size_t errors) {
  if (errors == 0) return 0;
  double sum = 0;
  size_t found = 0;
  for (size_t r = 0; r < hits.size(); ++r)
    if (hits[r]) sum += static_cast<double>(++found) / static_cast<double>(r + 1);
  return sum / static_cast<double>(errors);
}

}  // namespace

ManifestScore scoreAgainstManifest(const ReviewReport& report, const NoiseManifest& manifest, const Dataset& ds, const Ontology& ontology,
                                   Semantics semantics) {
  using K = InjectedError::Kind;
  const VocabularyAxioms axioms(ontology, ds.classes, ds.predicates, semantics);
  const Reasoner reasoner(ontology, axioms.binding, semantics);
  std::map<std::string, const SceneGraph*> images;
  for (const SceneGraph& g : ds.images) images.emplace(g.id, &g);
  std::map<Key, size_t> wrong, reversed, missing;  // -> error index
  std::map<std::tuple<std::string, int, int>, size_t> duplicates;
  std::map<std::string, std::set<std::tuple<int, int, int>>> closures;
  ManifestScore out;
  for (size_t e = 0; e < manifest.errors.size(); ++e) {
    const InjectedError& x = manifest.errors[e];
    if (x.kind == K::WrongPredicate) wrong[{x.image, x.annotated.s, x.annotated.p, x.annotated.o}] = e;
    if (x.kind == K::Reversed) reversed[{x.image, x.annotated.s, x.annotated.p, x.annotated.o}] = e;
    if (x.kind == K::DuplicateBox) duplicates[{x.image, std::min(x.object, x.of), std::max(x.object, x.of)}] = e;
    if (x.kind == K::Missing) {
      ++out.missingDropped;
      auto it = images.find(x.image);
      if (it == images.end()) continue;
      auto& closure = closures[x.image];
      if (closure.empty())
        for (const Triplet& t : reasoner.closure(*it->second).triplets) closure.insert({t.s, t.p, t.o});
      if (closure.count({x.truth.s, x.truth.p, x.truth.o})) continue;  // still implied: not lost
      ++out.missingLost;
      missing[{x.image, x.truth.s, x.truth.p, x.truth.o}] = e;
      if (const int r = axioms.restated(x.truth.p); r >= 0) missing[{x.image, x.truth.o, r, x.truth.s}] = e;
    }
  }
  auto score = [&](const std::string& name, const std::vector<FindingKind>& kinds, const std::vector<const std::map<Key, size_t>*>& targets,
                   size_t errors, size_t cutoff) {
    KindScore k;
    k.kind = name;
    k.errors = errors;
    k.cutoff = cutoff;
    std::set<size_t> matched;
    std::vector<bool> hits;
    for (const Finding& f : report.findings) {
      if (std::find(kinds.begin(), kinds.end(), f.kind) == kinds.end()) continue;
      ++k.findings;
      bool hit = false;
      const std::string& id = ds.images[f.image].id;
      if (f.kind == FindingKind::DuplicateBox && f.objects.size() == 2) {
        auto it = duplicates.find({id, std::min(f.objects[0], f.objects[1]), std::max(f.objects[0], f.objects[1])});
        hit = it != duplicates.end() && matched.insert(it->second).second;
      } else if (f.triplet) {
        for (const auto* t : targets) {
          auto it = t->find({id, f.triplet->s, f.triplet->p, f.triplet->o});
          if (it != t->end() && matched.insert(it->second).second) {
            hit = true;
            break;
          }
        }
      }
      hits.push_back(hit);
      if (cutoff && hits.size() == cutoff) k.recallAtCutoff = errors ? static_cast<double>(matched.size()) / static_cast<double>(errors) : 0;
    }
    if (cutoff && hits.size() < cutoff) k.recallAtCutoff = errors ? static_cast<double>(matched.size()) / static_cast<double>(errors) : 0;
    k.matched = matched.size();
    k.averagePrecision = averagePrecision(hits, errors);
    out.kinds.push_back(k);
  };
  score("wrong-predicate", {FindingKind::WrongPredicate}, {&wrong}, manifest.count(K::WrongPredicate), 0);
  score("reversed", {FindingKind::Reversed}, {&reversed}, manifest.count(K::Reversed), 0);
  score("wrong-or-reversed", {FindingKind::WrongPredicate, FindingKind::Reversed}, {&wrong, &reversed},
        manifest.count(K::WrongPredicate) + manifest.count(K::Reversed), 0);
  score("missing", {FindingKind::Missing}, {&missing}, out.missingLost, 2 * out.missingLost);
  score("duplicate-box", {FindingKind::DuplicateBox}, {}, manifest.count(K::DuplicateBox), 0);
  return out;
}

std::string manifestScoreMarkdown(const ManifestScore& s) {
  std::string out = "| kind | errors | findings | matched | AP | recall at cut-off |\n|---|---:|---:|---:|---:|---|\n";
  for (const KindScore& k : s.kinds) {
    char ap[16], rc[48];
    std::snprintf(ap, sizeof ap, "%.3f", k.averagePrecision);
    if (k.cutoff) std::snprintf(rc, sizeof rc, "%.3f at %zu", k.recallAtCutoff, k.cutoff);
    else rc[0] = 0;
    out += "| " + k.kind + " | " + std::to_string(k.errors) + " | " + std::to_string(k.findings) + " | " + std::to_string(k.matched) + " | " + ap + " | " +
           rc + " |\n";
  }
  char line[160];
  std::snprintf(line, sizeof line, "\nmissing: %zu triplets dropped, %zu of them lost (the rest still implied by the annotation)\n", s.missingDropped,
                s.missingLost);
  return out + line;
}

}  // namespace ogsgg
