#include "core/ontology/scene_binding.h"

#include "core/util/text.h"

namespace ogsgg {
namespace {

template <typename Entity>
std::string ambiguity(const std::vector<Entity>& entities, const NameMatch& m) {
  std::vector<std::string> iris;
  for (int c : m.candidates) iris.push_back("<" + entities[static_cast<size_t>(c)].iri + ">");
  return join(iris, ", ");
}

}  // namespace

SceneBinding SceneBinding::bind(const Ontology& ontology, const Vocabulary& classes, const Vocabulary& predicates) {
  SceneBinding b;
  b.classNames = classes.names();
  b.predicateNames = predicates.names();
  b.predicateOf.assign(static_cast<size_t>(ontology.propertyCount()), -1);
  const std::vector<NameMatch> classMatches = ontology.matchClasses(classes.names());
  const std::vector<NameMatch> predicateMatches = ontology.matchProperties(predicates.names());
  for (size_t c = 0; c < classMatches.size(); ++c) {
    const std::string& name = classes.names()[c];
    const NameMatch& m = classMatches[c];
    b.classes.push_back(m.index);
    if (m.candidates.empty()) b.problems.push_back("class \"" + name + "\" matches no ontology class");
    else if (!m.ok()) b.problems.push_back("class \"" + name + "\" is ambiguous: " + ambiguity(ontology.classes(), m));
  }
  for (int i = 0; i < predicates.size(); ++i) {
    const std::string& name = predicates.name(i);
    const NameMatch& m = predicateMatches[static_cast<size_t>(i)];
    b.predicates.push_back(m.index);
    if (m.candidates.empty()) {
      b.problems.push_back("predicate \"" + name + "\" matches no ontology object property");
    } else if (!m.ok()) {
      b.problems.push_back("predicate \"" + name + "\" is ambiguous: " + ambiguity(ontology.properties(), m));
    } else if (b.predicateOf[static_cast<size_t>(m.index)] >= 0) {
      b.problems.push_back("predicates \"" + predicates.name(b.predicateOf[static_cast<size_t>(m.index)]) + "\" and \"" + name +
                           "\" both match " + ontology.property(m.index).label + "; the first is used for implied triplets");
    } else {
      b.predicateOf[static_cast<size_t>(m.index)] = i;
    }
  }
  return b;
}

size_t SceneBinding::addOntologyNames(const Ontology& ontology, Vocabulary& classes, Vocabulary& predicates) {
  const SceneBinding b = bind(ontology, classes, predicates);
  size_t added = 0;
  std::vector<char> named(static_cast<size_t>(ontology.classCount()), 0);
  for (int k : b.classes)
    if (k >= 0) named[static_cast<size_t>(k)] = 1;
  for (int k : ontology.declaredClasses()) {
    const std::string& label = ontology.cls(k).label;
    if (named[static_cast<size_t>(k)] || label.empty() || classes.find(label)) continue;
    classes.add(label);
    ++added;
  }
  for (int p = 0; p < ontology.propertyCount(); ++p) {
    const std::string& label = ontology.property(p).label;
    if (b.predicateOf[static_cast<size_t>(p)] >= 0 || label.empty() || predicates.find(label)) continue;
    predicates.add(label);
    ++added;
  }
  return added;
}

int SceneBinding::ontologyClass(int vocabClass) const {
  return vocabClass >= 0 && vocabClass < static_cast<int>(classes.size()) ? classes[static_cast<size_t>(vocabClass)] : -1;
}

int SceneBinding::ontologyProperty(int vocabPredicate) const {
  return vocabPredicate >= 0 && vocabPredicate < static_cast<int>(predicates.size()) ? predicates[static_cast<size_t>(vocabPredicate)] : -1;
}

}  // namespace ogsgg
