#pragma once
// Reasoner over one scene graph (DESIGN.md "Reasoning"): its closure under the symmetric, inverse,
// transitive and subproperty rules (the augmentation of OG-SGG §3.2) and, under Semantics::Restrictions,
// property chains; and the list of axiom violations an annotator should see (with the ∀ / ≤ 0 / ≤ 1 class
// restrictions under Semantics::Restrictions), each with the axiom, the objects and a one-line explanation.

#include <functional>
#include <string>
#include <vector>

#include "core/ontology/ontology.h"
#include "core/ontology/scene_binding.h"
#include "core/scene/scene_graph.h"

namespace ogsgg {

/** A triplet in ontology terms: objects of the scene, an ontology property. */
struct Fact {
  int s = -1;
  int property = -1;
  int o = -1;
  bool asserted = true;
  bool operator==(const Fact& f) const { return s == f.s && property == f.property && o == f.o; }
};

/** The rule that implies a triplet. */
enum class ImplicationRule { Symmetric, InverseOf, SubPropertyOf, Transitive, Chain };
/** "symmetric", "inverse", "subproperty", "transitive", "chain": the rule's kind, as reports count them. */
const char* implicationRuleName(ImplicationRule rule);

/** An implied triplet and the rule that gave it. */
struct Implication {
  Triplet triplet;   // in the vocabulary's predicate ids
  ImplicationRule kind = ImplicationRule::Symmetric;
  std::string rule;  // for people: "symmetric", "inverse of on top of", "transitive", "subproperty of near",
                     // "chain on top of ∘ part of ⊑ on top of"
  Fact from;         // the fact it was derived from (ontology terms; a chain's: its first step)
  /** One statement said the other way round: an inverse or symmetric implication. */
  bool reverses() const { return kind == ImplicationRule::Symmetric || kind == ImplicationRule::InverseOf; }
};

struct ClosureOptions {
  /** Emit p(a,a) for a reflexive p when the rules derive it. Off: never emit self-loops. */
  bool reflexiveLoops = false;
};

struct Violation {
  enum class Kind { Domain, Range, Functional, InverseFunctional, Asymmetric, Irreflexive, DisjointTyping, UnknownPredicate, UnknownClass,
                    Restriction,  // ∀ / ≤ 0 on a class: the other end is not admitted
                    AtMostOne };  // ≤ 1 on a class: a second object
  Kind kind = Kind::Domain;
  int property = -1;           // ontology property involved, if any
  std::vector<int> objects;    // scene object indices involved
  std::vector<Fact> facts;     // the triplets involved (asserted or implied)
  std::string axiom;           // "domain of sitting on", "sitting on is functional", ...
  std::string explanation;     // one human sentence
};
const char* violationKindName(Violation::Kind kind);

class Reasoner {
 public:
  Reasoner(const Ontology& ontology, SceneBinding binding, Semantics semantics = Semantics::Restrictions);

  const SceneBinding& binding() const { return m_binding; }
  const Ontology& ontology() const { return m_onto; }
  Semantics semantics() const { return m_semantics; }

  /** The scene with every implied triplet added (predicates of the vocabulary only; asserted ones kept as they are). */
  SceneGraph closure(const SceneGraph& scene, const ClosureOptions& options = {}, std::vector<Implication>* implied = nullptr) const;
  /** Every violation, asserted triplets first; one report per conflict. */
  std::vector<Violation> violations(const SceneGraph& scene) const;

  /** "chair 2": the object's class name and its number among objects of that class (1-based). */
  std::string objectName(const SceneGraph& scene, int object) const;

 private:
  struct FactSet;
  /** `checkedOnly`: skip transitive closures that no characteristic check can see (violations()). */
  void saturate(FactSet& facts, bool checkedOnly = false) const;
  /** Chains p ⊑ q1 ∘ … ∘ qn over the facts: whether any fact was added. */
  bool applyChains(FactSet& facts) const;
  void restrictionViolations(const FactSet& facts, const std::vector<int>& classOf, const std::function<std::string(int)>& name,
                             std::vector<Violation>& out) const;
  /** Per property: whether it, or a property its facts imply through inverse / subproperty axioms, is
   *  functional, inverse functional, asymmetric or irreflexive (so its closure matters to violations). */
  std::vector<bool> m_checked;

  const Ontology& m_onto;
  SceneBinding m_binding;
  Semantics m_semantics = Semantics::Restrictions;
  std::vector<int> m_chained;  // properties with chains (Semantics::Restrictions)
};

}  // namespace ogsgg
