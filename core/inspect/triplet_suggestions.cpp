#include "core/inspect/triplet_suggestions.h"

#include <limits>

#include "core/ontology/scene_binding.h"

namespace ogsgg {

std::vector<Suggestion> suggestTriplets(const Ontology& ontology, const Dataset& dataset, const SceneGraph& image, const ScoreTable& scores, int limit,
                                        const std::set<Triplet>& rejected) {
  std::vector<Suggestion> out;
  const int n = static_cast<int>(image.objects.size());
  if (n < 2 || limit <= 0 || scores.objects() != n || scores.predicates() != dataset.predicates.size()) return out;
  // The annotation first: above every score, so the axioms judge the model's triplets against it.
  ScoreTable ranked = scores;
  const float annotated = std::numeric_limits<float>::max();
  for (const Triplet& t : image.triplets) ranked.at(ScoreTable::rowOf(t.s, t.o, n), t.p) = annotated;
  // A rejected triplet is not offered again; nor does it stand in the way of another.
  for (const Triplet& t : rejected)
    if (t.s >= 0 && t.s < n && t.o >= 0 && t.o < n && t.s != t.o && t.p >= 0 && t.p < ranked.predicates() && !image.hasTriplet(t))
      ranked.at(ScoreTable::rowOf(t.s, t.o, n), t.p) = std::numeric_limits<float>::quiet_NaN();
  const SceneBinding binding = SceneBinding::bind(ontology, dataset.classes, dataset.predicates);
  const PostProcessor post(ontology, {binding.predicates, binding.classes, binding.predicateOf}, PostLevel::Axioms);
  PostResult result;
  post.run(image, ranked, dataset.predicates.size(), static_cast<int>(image.triplets.size()) + limit, result);
  // An implied triplet comes right after the one that implies it; a later, counted one that an earlier
  // triplet implies (the other direction of a symmetric or inverse pair) is the same fact again.
  std::set<Triplet> implied;
  for (const RankedTriplet& r : result.ranked) {
    const Triplet t{r.s, r.p, r.o};
    if (r.implied) {  // follows from the annotation or a suggestion: "Show implied triplets" (I) draws it
      implied.insert(t);
      continue;
    }
    if (image.hasTriplet(t) || rejected.count(t) || implied.count(t)) continue;
    out.push_back({t, r.score});
    if (static_cast<int>(out.size()) == limit) break;
  }
  return out;
}

}  // namespace ogsgg
