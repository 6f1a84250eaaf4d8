#pragma once
// How the vg-like profile's annotators write a scene (issue 20), shaped like VG-SGG: its 50 predicates
// with their long tail (on, has, wearing, of, in, near make up most triplets), possessive and vague
// predicates that no robot ontology maps, synonyms (wearing / wears, laying on / lying on), sparse
// annotation that favours what annotators write most (supports, parts, clothing), and VG-like noise:
// some triplets worded wrongly, some reversed.

#include <random>
#include <string>
#include <vector>

#include "core/synth/scene_generator.h"

namespace ogsgg::synth {

/** VG-SGG's 50 predicates, most frequent first. */
const std::vector<std::string>& vgSggPredicates();
/** The share of VG-SGG's training triplets each predicate has, in vgSggPredicates() order (sums to 1). */
const std::vector<double>& vgSggPredicateShares();
/** The wordings the vg-like annotators may use for a relation (without weights). */
const std::vector<std::string>& vgWordingNames(Rel r);

/** Adds the annotated triplets of one scene to g (objects already there; worldToScene maps world objects to them). */
void annotateVgLike(std::vector<TrueRelation> seen, const std::vector<int>& worldToScene, std::mt19937& rng, SceneGraph& g);

}  // namespace ogsgg::synth
