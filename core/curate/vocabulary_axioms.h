#pragma once
// What the curation code asks of the ontology, over a dataset's vocabulary ids: C, and how a triplet is stated the
// other way round. One binding and one tensor per dataset, shared by the noise, the review, its scoring and the
// ranking.

#include "core/ontology/constraint_tensor.h"
#include "core/ontology/scene_binding.h"
#include "core/scene/dataset.h"

namespace ogsgg {

struct VocabularyAxioms {
  SceneBinding binding;
  ConstraintTensor C;
  std::vector<int> inverse;     // vocabulary predicate -> the vocabulary predicate of its inverse, or -1
  std::vector<bool> symmetric;  // vocabulary predicate

  VocabularyAxioms(const Ontology& ontology, const Vocabulary& classes, const Vocabulary& predicates, Semantics semantics);
  /** C[cs][co][p]; false when a class or the predicate is unknown to the ontology. */
  bool allowed(int cs, int co, int p) const;
  /** C refuses it: all three known to the ontology and the cell false (an unknown name is never refused). */
  bool refuses(int cs, int co, int p) const;
  /** The predicate of the same fact stated the other way round: itself when symmetric, else its inverse, or -1. */
  int restated(int p) const { return symmetric[static_cast<size_t>(p)] ? p : inverse[static_cast<size_t>(p)]; }
};

}  // namespace ogsgg
