#include "core/curate/vocabulary_axioms.h"

namespace ogsgg {

VocabularyAxioms::VocabularyAxioms(const Ontology& ontology, const Vocabulary& classes, const Vocabulary& predicates, Semantics semantics)
    : binding(SceneBinding::bind(ontology, classes, predicates)), C(ConstraintTensor::build(ontology, binding.classes, semantics)) {
  const size_t P = static_cast<size_t>(predicates.size());
  inverse.assign(P, -1);
  symmetric.assign(P, false);
  for (size_t p = 0; p < P; ++p) {
    const int prop = binding.ontologyProperty(static_cast<int>(p));
    if (prop < 0) continue;
    symmetric[p] = ontology.property(prop).has(Characteristic::Symmetric);
    for (int inv : ontology.property(prop).inverses)
      if (binding.predicateOf[static_cast<size_t>(inv)] >= 0) inverse[p] = binding.predicateOf[static_cast<size_t>(inv)];
  }
}

bool VocabularyAxioms::allowed(int cs, int co, int p) const {
  const int prop = binding.ontologyProperty(p);
  return prop >= 0 && binding.ontologyClass(cs) >= 0 && binding.ontologyClass(co) >= 0 && C.allowed(cs, co, prop);
}

bool VocabularyAxioms::refuses(int cs, int co, int p) const {
  const int prop = binding.ontologyProperty(p);
  return prop >= 0 && binding.ontologyClass(cs) >= 0 && binding.ontologyClass(co) >= 0 && !C.allowed(cs, co, prop);
}

}  // namespace ogsgg
