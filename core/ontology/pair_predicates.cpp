#include "core/ontology/pair_predicates.h"

#include <set>

#include "core/ontology/reasoner.h"
#include "core/ontology/scene_binding.h"

namespace ogsgg {

std::vector<PairPredicate> pairPredicates(const Ontology& ontology, const Vocabulary& classes, const Vocabulary& datasetPredicates,
                                          const SceneGraph& image, int subject, int object, Semantics semantics) {
  std::vector<PairPredicate> allowed, warned, refused;
  // The image's triplets keep their ids; the ontology's names are added to a copy of the vocabulary.
  Vocabulary predicates = datasetPredicates;
  std::vector<int> offered;
  for (const ObjectProperty& p : ontology.properties()) offered.push_back(predicates.add(p.label));
  const Reasoner check(ontology, SceneBinding::bind(ontology, classes, predicates), semantics);
  SceneGraph g = image;
  std::multiset<std::string> before;
  for (const Violation& v : check.violations(g)) before.insert(v.explanation);
  const size_t asserted = g.triplets.size();
  for (const int p : offered) {
    const std::string& name = predicates.name(p);
    if (g.hasTriplet({subject, p, object})) {
      allowed.push_back({name, true, {}, "already annotated"});
      continue;
    }
    g.triplets.resize(asserted);
    g.triplets.push_back({subject, p, object});
    std::vector<std::string> reasons, warnings;
    std::multiset<std::string> old = before;
    for (const Violation& v : check.violations(g)) {
      if (auto it = old.find(v.explanation); it != old.end()) {  // there before this triplet
        old.erase(it);
        continue;
      }
      switch (v.kind) {
        case Violation::Kind::Domain:
        case Violation::Kind::Range:
        case Violation::Kind::Restriction: reasons.push_back(v.explanation); break;
        case Violation::Kind::Functional:
        case Violation::Kind::InverseFunctional:
        case Violation::Kind::Asymmetric:
        case Violation::Kind::AtMostOne: warnings.push_back(v.explanation); break;
        default: break;
      }
    }
    auto joined = [](const std::vector<std::string>& parts) {
      std::string out;
      for (const std::string& s : parts) out += (out.empty() ? "" : "; ") + s;
      return out;
    };
    if (!reasons.empty()) refused.push_back({name, false, joined(reasons), {}});
    else if (!warnings.empty()) warned.push_back({name, true, {}, joined(warnings)});
    else allowed.push_back({name, true, {}, {}});
  }
  allowed.insert(allowed.end(), warned.begin(), warned.end());
  allowed.insert(allowed.end(), refused.begin(), refused.end());
  return allowed;
}

std::optional<Triplet> otherStatement(const Ontology& ontology, const Vocabulary& classes, const Vocabulary& predicates, const SceneGraph& image,
                                      const Triplet& t) {
  SceneGraph alone = image;
  alone.triplets = {t};
  const Reasoner reasoner(ontology, SceneBinding::bind(ontology, classes, predicates), Semantics::Paper);  // (inverse and symmetry only)
  std::vector<Implication> implied;
  reasoner.closure(alone, {}, &implied);
  for (const Implication& i : implied)
    if (i.reverses() && i.triplet.s == t.o && i.triplet.o == t.s) return i.triplet;
  return std::nullopt;
}

}  // namespace ogsgg
