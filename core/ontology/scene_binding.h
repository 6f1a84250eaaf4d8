#pragma once
// SceneBinding: a dataset's class and predicate vocabularies matched to an ontology by label
// (DESIGN.md "Ontology": case-insensitive, spaces/underscores/CamelCase ignored). Names with no
// match, or with several, are reported by name and left unbound; nothing is guessed.

#include <string>
#include <vector>

#include "core/ontology/ontology.h"
#include "core/scene/vocabulary.h"

namespace ogsgg {

struct SceneBinding {
  std::vector<int> classes;        // vocabulary class id -> ontology class index, or -1
  std::vector<int> predicates;     // vocabulary predicate id -> ontology property index, or -1
  std::vector<int> predicateOf;    // ontology property index -> vocabulary predicate id, or -1
  std::vector<std::string> classNames;      // the vocabulary's names, for messages
  std::vector<std::string> predicateNames;
  std::vector<std::string> problems;        // one sentence per unmatched or ambiguous name

  static SceneBinding bind(const Ontology& ontology, const Vocabulary& classes, const Vocabulary& predicates);
  /** Appends to the vocabularies, by label, the ontology's declared classes and its object properties that no name of
   *  them matches (ids already given keep their meaning): what a labelling config written for the ontology lists.
   *  Returns how many names were added. */
  static size_t addOntologyNames(const Ontology& ontology, Vocabulary& classes, Vocabulary& predicates);
  int ontologyClass(int vocabClass) const;
  int ontologyProperty(int vocabPredicate) const;
};

}  // namespace ogsgg
