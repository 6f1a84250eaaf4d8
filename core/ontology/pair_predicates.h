#pragma once
// What the ontology says of one more triplet between two objects of an image, for an annotator choosing a
// predicate (the studio's predicate picker) and for a suggestion stated the other way round. No Qt: the studio,
// the CLI and tests call the same code.

#include <optional>
#include <string>
#include <vector>

#include "core/ontology/ontology.h"
#include "core/scene/scene_graph.h"
#include "core/scene/vocabulary.h"

namespace ogsgg {

/** A predicate offered for a (subject, object) pair: allowed by the ontology (domain, range and, under the restrictions
 *  semantics, ∀ / ≤ 0 class restrictions), or why not; and, when allowed, the conflict it would make with the image's
 *  other triplets (functional, inverse-functional, asymmetric, and a ≤ 1 class restriction). */
struct PairPredicate {
  std::string name;
  bool allowed = true;
  std::string reason;   // "cup 1 sitting on chair 2: the domain of sitting on is person; cup 1 is a ..."
  std::string warning;  // "person 1 sitting on 2 objects (chair 1, chair 2), but sitting on is functional ..."
};

/** Every ontology predicate tried as one more triplet of the whole image (objects named as everywhere else):
 *  allowed ones first, then those that clash with a triplet already there, then the refused ones. Triplets use
 *  ids of `predicates`; the ontology's predicates are added to a copy of it as needed. */
std::vector<PairPredicate> pairPredicates(const Ontology& ontology, const Vocabulary& classes, const Vocabulary& predicates, const SceneGraph& image,
                                          int subject, int object, Semantics semantics = Semantics::Restrictions);

/** The same fact stated the other way round, if the ontology gives one: a symmetric predicate with subject and
 *  object swapped, or the inverse predicate (on top of → below), in `predicates`' ids. */
std::optional<Triplet> otherStatement(const Ontology& ontology, const Vocabulary& classes, const Vocabulary& predicates, const SceneGraph& image,
                                      const Triplet& triplet);

}  // namespace ogsgg
