#pragma once
// Triplets to suggest to an annotator: the model's ranking on the image's boxes, post-processed at level
// axioms with the triplets already annotated ranked first, so nothing the ontology refuses given the current
// annotation is suggested: not a predicate outside its domain and range, nor a second object of a functional
// predicate's subject, nor the reverse of an annotated asymmetric triplet. Annotated and rejected triplets
// are left out, and so are those the axioms imply from the annotation or a better suggestion (an inverse, a
// symmetric twin): they follow, and the studio draws them with "Show implied triplets".

#include <set>
#include <vector>

#include "core/eval/post_processor.h"
#include "core/ontology/ontology.h"
#include "core/scene/dataset.h"
#include "core/scores/score_table.h"

namespace ogsgg {

struct Suggestion {
  Triplet triplet;  // p: the dataset predicate
  float score = 0;
};

/** At most `limit` suggestions, best first; `scores` columns = dataset.predicates. */
std::vector<Suggestion> suggestTriplets(const Ontology& ontology, const Dataset& dataset, const SceneGraph& image, const ScoreTable& scores, int limit,
                                        const std::set<Triplet>& rejected = {});

}  // namespace ogsgg
