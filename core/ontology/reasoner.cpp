#include "core/ontology/reasoner.h"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "core/util/text.h"

namespace ogsgg {

const char* violationKindName(Violation::Kind kind) {
  switch (kind) {
    case Violation::Kind::Domain: return "domain";
    case Violation::Kind::Range: return "range";
    case Violation::Kind::Functional: return "functional";
    case Violation::Kind::InverseFunctional: return "inverse functional";
    case Violation::Kind::Asymmetric: return "asymmetric";
    case Violation::Kind::Irreflexive: return "irreflexive";
    case Violation::Kind::DisjointTyping: return "disjoint typing";
    case Violation::Kind::UnknownPredicate: return "unknown predicate";
    case Violation::Kind::UnknownClass: return "unknown class";
    case Violation::Kind::Restriction: return "class restriction";
    case Violation::Kind::AtMostOne: return "at most one";
  }
  return "?";
}

// Facts with provenance and the two indices the transitive rule needs.
struct Reasoner::FactSet {
  // Why a fact holds, kept small (the text is made only for closure()'s output).
  enum class Rule : uint8_t { Asserted, Symmetric, InverseOf, SubPropertyOf, Transitive, Chain };
  struct Why {
    Rule rule = Rule::Asserted;
    int property = -1;  // InverseOf: the fact's own property's inverse source; SubPropertyOf: the super property; Chain: the chain's property
    int chain = -1;     // Chain: which of its chains
  };
  std::vector<Fact> facts;
  std::vector<Why> why;    // per fact
  std::vector<int> from;   // per fact: index of the fact it came from, -1 if asserted
  std::unordered_map<uint64_t, int> index;
  std::map<int, std::vector<int>> byProperty;  // transitive properties: their facts
  std::map<int, size_t> closedCount;           // transitive properties: facts they had when last closed
  std::vector<bool> transitive;                // per ontology property
  std::vector<std::vector<int>> ofProperty;    // properties in a chain: their facts (empty for the others)
  std::vector<bool> inChain;
  size_t chainedCount = 0;                     // facts there were when the chains last ran

  static uint64_t key(int s, int p, int o) {
    return (static_cast<uint64_t>(static_cast<uint32_t>(p)) << 42) ^ (static_cast<uint64_t>(static_cast<uint32_t>(s)) << 21) ^
           static_cast<uint64_t>(static_cast<uint32_t>(o));
  }

  // Scenes of up to a few hundred objects index every (s, p, o) cell directly; larger ones hash.
  std::vector<int> dense;
  size_t objects = 0, properties = 0;
  FactSet(const Ontology& onto, size_t objectCount, size_t expected) : objects(objectCount), properties(static_cast<size_t>(onto.propertyCount())) {
    for (int p = 0; p < onto.propertyCount(); ++p) transitive.push_back(onto.property(p).has(Characteristic::Transitive));
    inChain.assign(properties, false);
    ofProperty.resize(properties);
    if (objects * objects * properties <= (size_t{1} << 24)) dense.assign(objects * objects * properties, -1);
    else index.reserve(expected * 4);
    facts.reserve(expected * 2);
  }
  bool inRange(const Fact& f) const {
    return f.s >= 0 && f.o >= 0 && static_cast<size_t>(f.s) < objects && static_cast<size_t>(f.o) < objects;
  }
  size_t cell(int s, int p, int o) const { return (static_cast<size_t>(p) * objects + static_cast<size_t>(s)) * objects + static_cast<size_t>(o); }
  /** The fact's position, or -1. */
  int find(int s, int p, int o) const {
    if (!dense.empty()) return inRange({s, p, o, true}) ? dense[cell(s, p, o)] : -1;
    auto it = index.find(key(s, p, o));
    return it == index.end() ? -1 : it->second;
  }
  bool add(Fact f, Why reason, int source) {
    if (!dense.empty() && inRange(f)) {
      int& slot = dense[cell(f.s, f.property, f.o)];
      if (slot >= 0) return false;
      slot = static_cast<int>(facts.size());
    } else if (!index.emplace(key(f.s, f.property, f.o), static_cast<int>(facts.size())).second) {
      return false;
    }
    if (transitive[static_cast<size_t>(f.property)]) byProperty[f.property].push_back(static_cast<int>(facts.size()));
    if (inChain[static_cast<size_t>(f.property)]) ofProperty[static_cast<size_t>(f.property)].push_back(static_cast<int>(facts.size()));
    facts.push_back(f);
    why.push_back(reason);
    from.push_back(source);
    return true;
  }
  ImplicationRule ruleOf(size_t i) const {
    switch (why[i].rule) {
      case Rule::Asserted:
      case Rule::Symmetric: return ImplicationRule::Symmetric;
      case Rule::InverseOf: return ImplicationRule::InverseOf;
      case Rule::SubPropertyOf: return ImplicationRule::SubPropertyOf;
      case Rule::Transitive: return ImplicationRule::Transitive;
      case Rule::Chain: return ImplicationRule::Chain;
    }
    return ImplicationRule::Symmetric;
  }
  std::string text(size_t i, const Ontology& onto) const {
    switch (why[i].rule) {
      case Rule::Asserted: return "";
      case Rule::Symmetric: return "symmetric";
      case Rule::InverseOf: return "inverse of " + onto.property(why[i].property).label;
      case Rule::SubPropertyOf: return "subproperty of " + onto.property(why[i].property).label;
      case Rule::Transitive: return "transitive";
      case Rule::Chain: return "chain " + onto.describeChain(why[i].property, static_cast<size_t>(why[i].chain));
    }
    return "";
  }
};

const char* implicationRuleName(ImplicationRule rule) {
  switch (rule) {
    case ImplicationRule::Symmetric: return "symmetric";
    case ImplicationRule::InverseOf: return "inverse";
    case ImplicationRule::SubPropertyOf: return "subproperty";
    case ImplicationRule::Transitive: return "transitive";
    case ImplicationRule::Chain: return "chain";
  }
  return "?";
}

Reasoner::Reasoner(const Ontology& ontology, SceneBinding binding, Semantics semantics)
    : m_onto(ontology), m_binding(std::move(binding)), m_semantics(semantics) {
  const int n = ontology.propertyCount();
  m_checked.assign(static_cast<size_t>(n), false);
  if (semantics == Semantics::Restrictions) {
    for (int p = 0; p < n; ++p)
      if (!ontology.property(p).chains.empty()) m_chained.push_back(p);
    // A restriction sees the closure of every predicate it reaches.
    for (const RestrictionRule& rule : ontology.restrictionRules())
      for (int p = 0; p < n; ++p)
        if (RestrictionRule::has(rule.forward, p) || RestrictionRule::has(rule.backward, p)) m_checked[static_cast<size_t>(p)] = true;
  }
  for (int start = 0; start < n; ++start) {
    std::vector<int> todo{start};
    std::vector<bool> seen(static_cast<size_t>(n), false);
    seen[static_cast<size_t>(start)] = true;
    while (!todo.empty() && !m_checked[static_cast<size_t>(start)]) {  // (already true: a restriction reaches it)
      const ObjectProperty& p = ontology.property(todo.back());
      todo.pop_back();
      if (p.has(Characteristic::Functional) || p.has(Characteristic::InverseFunctional) || p.has(Characteristic::Asymmetric) ||
          p.has(Characteristic::Irreflexive))
        m_checked[static_cast<size_t>(start)] = true;
      for (const auto* next : {&p.inverses, &p.superProperties})
        for (int q : *next)
          if (!seen[static_cast<size_t>(q)]) {
            seen[static_cast<size_t>(q)] = true;
            todo.push_back(q);
          }
    }
  }
}

std::string Reasoner::objectName(const SceneGraph& scene, int object) const {
  const int cls = scene.objects.at(static_cast<size_t>(object)).cls;
  const int number = objectNumber(scene, object);
  const int onto = m_binding.ontologyClass(cls);
  const std::string name = cls >= 0 && cls < static_cast<int>(m_binding.classNames.size()) ? m_binding.classNames[static_cast<size_t>(cls)]
                           : onto >= 0                                                     ? m_onto.cls(onto).label
                                                                                           : "object";
  return name + " " + std::to_string(number);
}

// OG-SGG §3.2 augmentation, to a fixpoint: symmetric p(a,b) -> p(b,a); p inverseOf q: p(a,b) -> q(b,a);
// transitive p(a,b), p(b,c) -> p(a,c); p subPropertyOf q: p(a,b) -> q(a,b). Facts of properties the
// vocabulary lacks are kept while saturating, so chains through them still yield what it has.
void Reasoner::saturate(FactSet& set, bool checkedOnly) const {
  using Rule = FactSet::Rule;
  size_t next = 0;
  for (;;) {
    for (; next < set.facts.size(); ++next) {
      const Fact f = set.facts[next];
      const ObjectProperty& p = m_onto.property(f.property);
      const int src = static_cast<int>(next);
      if (p.has(Characteristic::Symmetric)) set.add({f.o, f.property, f.s, false}, {Rule::Symmetric, -1, -1}, src);
      for (int q : p.inverses) set.add({f.o, q, f.s, false}, {Rule::InverseOf, f.property, -1}, src);
      for (int q : p.superProperties) set.add({f.s, q, f.o, false}, {Rule::SubPropertyOf, q, -1}, src);
    }
    // Transitive properties: every path a → … → c gives p(a, c), found by a search from each subject
    // (linear in the property's facts per subject, instead of joining each new fact with its neighbours).
    bool added = false;
    for (auto& [p, facts] : set.byProperty) {
      if (facts.size() == set.closedCount[p]) continue;  // nothing new since this property was last closed
      if (checkedOnly && !m_checked[static_cast<size_t>(p)]) continue;  // its closure changes no violation
      int n = 0;
      for (int i : facts) n = std::max({n, set.facts[static_cast<size_t>(i)].s + 1, set.facts[static_cast<size_t>(i)].o + 1});
      std::vector<std::vector<std::pair<int, int>>> out(static_cast<size_t>(n));  // subject -> (object, fact index)
      for (int i : facts) out[static_cast<size_t>(set.facts[static_cast<size_t>(i)].s)].emplace_back(set.facts[static_cast<size_t>(i)].o, i);
      std::vector<int> via(static_cast<size_t>(n)), stamp(static_cast<size_t>(n), -1);  // reached node -> first fact of its path
      std::vector<int> queue;
      std::vector<std::pair<int, int>> found;  // (node, via) of one search, added after it
      for (int start = 0; start < n; ++start) {
        if (out[static_cast<size_t>(start)].empty()) continue;
        queue.clear();
        auto reach = [&](int node, int first) {
          if (stamp[static_cast<size_t>(node)] == start) return;
          stamp[static_cast<size_t>(node)] = start;
          via[static_cast<size_t>(node)] = first;
          queue.push_back(node);
        };
        for (const auto& [o, i] : out[static_cast<size_t>(start)]) reach(o, i);
        for (size_t q = 0; q < queue.size(); ++q) {
          const int first = via[static_cast<size_t>(queue[q])];
          for (const auto& [o, i] : out[static_cast<size_t>(queue[q])]) reach(o, first);
        }
        for (int c : queue) added |= set.add({start, p, c, false}, {Rule::Transitive, -1, -1}, via[static_cast<size_t>(c)]);
      }
      set.closedCount[p] = facts.size();
    }
    added |= applyChains(set);
    if (!added) return;
  }
}

// p ⊑ q1 ∘ … ∘ qn: each fact of q1 starts a walk along facts of q2 … qn; every end c gives p(a, c) (never
// p(a, a): closure() drops self-loops unless asked). Runs only when facts arrived since it last ran.
bool Reasoner::applyChains(FactSet& set) const {
  if (m_chained.empty() || set.facts.size() == set.chainedCount) return false;
  if (set.chainedCount == 0) {
    bool first = false;
    for (int p : m_chained)
      for (const std::vector<int>& chain : m_onto.property(p).chains)
        for (int q : chain)
          if (!set.inChain[static_cast<size_t>(q)]) {
            set.inChain[static_cast<size_t>(q)] = true;
            first = true;
          }
    if (first) {  // index the facts that came before
      for (auto& v : set.ofProperty) v.clear();
      for (size_t i = 0; i < set.facts.size(); ++i)
        if (set.inChain[static_cast<size_t>(set.facts[i].property)]) set.ofProperty[static_cast<size_t>(set.facts[i].property)].push_back(static_cast<int>(i));
    }
  }
  set.chainedCount = set.facts.size();
  bool added = false;
  // Objects are the scene's (0 … objects−1): walks use per-step adjacency lists and a stamp per (start, step).
  const size_t n = set.objects;
  std::vector<std::vector<int>> adj;                  // this step's subject -> objects
  std::vector<std::vector<std::pair<int, int>>> first(n);  // step one: subject -> (object, fact)
  std::vector<int> stamp(n, -1), via(n), frontier, next;
  std::vector<std::vector<std::vector<int>>> steps;
  int stampId = 0;
  for (int p : m_chained) {
    const std::vector<std::vector<int>>& chains = m_onto.property(p).chains;
    for (size_t k = 0; k < chains.size(); ++k) {
      const std::vector<int>& chain = chains[k];
      for (auto& v : first) v.clear();
      for (int i : set.ofProperty[static_cast<size_t>(chain[0])]) {
        const Fact& f = set.facts[static_cast<size_t>(i)];
        if (set.inRange(f)) first[static_cast<size_t>(f.s)].emplace_back(f.o, i);
      }
      steps.assign(chain.size(), {});
      for (size_t step = 1; step < chain.size(); ++step) {
        steps[step].assign(n, {});
        for (int i : set.ofProperty[static_cast<size_t>(chain[step])]) {
          const Fact& f = set.facts[static_cast<size_t>(i)];
          if (set.inRange(f)) steps[step][static_cast<size_t>(f.s)].push_back(f.o);
        }
      }
      for (size_t a = 0; a < n; ++a) {
        if (first[a].empty()) continue;
        frontier.clear();
        ++stampId;
        for (const auto& [b, i] : first[a])
          if (stamp[static_cast<size_t>(b)] != stampId) {
            stamp[static_cast<size_t>(b)] = stampId;
            via[static_cast<size_t>(b)] = i;
            frontier.push_back(b);
          }
        for (size_t step = 1; step < chain.size() && !frontier.empty(); ++step) {
          next.clear();
          ++stampId;
          for (int b : frontier)
            for (int c : steps[step][static_cast<size_t>(b)])
              if (stamp[static_cast<size_t>(c)] != stampId) {
                stamp[static_cast<size_t>(c)] = stampId;
                via[static_cast<size_t>(c)] = via[static_cast<size_t>(b)];  // the walk's first fact
                next.push_back(c);
              }
          frontier.swap(next);
        }
        for (int c : frontier)
          added |= set.add({static_cast<int>(a), p, c, false}, {FactSet::Rule::Chain, p, static_cast<int>(k)}, via[static_cast<size_t>(c)]);
      }
    }
  }
  return added;
}

SceneGraph Reasoner::closure(const SceneGraph& scene, const ClosureOptions& options, std::vector<Implication>* implied) const {
  FactSet set(m_onto, scene.objects.size(), scene.triplets.size());
  for (const Triplet& t : scene.triplets) {
    const int p = m_binding.ontologyProperty(t.p);
    if (p >= 0) set.add({t.s, p, t.o, true}, {}, -1);
  }
  saturate(set);
  SceneGraph out = scene;
  // The triplets there are, hashed once an implied one is to be added to a large scene: SceneGraph::addTriplet's
  // linear test made a closure of 40,000 triplets quadratic (193 ms, now 4 ms); small scenes test linearly.
  std::unordered_set<uint64_t> have;
  const bool hashed = scene.triplets.size() + set.facts.size() > 64;
  bool filled = false;
  auto isNew = [&](const Triplet& t) {
    if (!hashed) return !out.hasTriplet(t);
    if (!filled) {
      filled = true;
      have.reserve(set.facts.size() + scene.triplets.size());
      for (const Triplet& x : scene.triplets) have.insert(FactSet::key(x.s, x.p, x.o));
    }
    return have.insert(FactSet::key(t.s, t.p, t.o)).second;
  };
  for (size_t i = 0; i < set.facts.size(); ++i) {
    const Fact& f = set.facts[i];
    if (f.asserted) continue;
    const int vocabPredicate = m_binding.predicateOf[static_cast<size_t>(f.property)];
    if (vocabPredicate < 0) continue;
    if (f.s == f.o && !(options.reflexiveLoops && m_onto.property(f.property).has(Characteristic::Reflexive))) continue;
    const Triplet t{f.s, vocabPredicate, f.o};
    if (!isNew(t)) continue;
    out.triplets.push_back(t);
    if (implied) implied->push_back({t, set.ruleOf(i), set.text(i, m_onto), set.facts[static_cast<size_t>(set.from[i])]});
  }
  return out;
}

std::vector<Violation> Reasoner::violations(const SceneGraph& scene) const {
  std::vector<Violation> out;
  // "chair 2" for every object, numbered once (objectName() alone is linear in the objects).
  std::vector<int> number(scene.objects.size());
  {
    std::unordered_map<int, int> seen;
    for (size_t i = 0; i < scene.objects.size(); ++i) number[i] = ++seen[scene.objects[i].cls];
  }
  auto name = [&](int i) {
    const int cls = scene.objects[static_cast<size_t>(i)].cls;
    const int onto = m_binding.ontologyClass(cls);
    const std::string base = cls >= 0 && cls < static_cast<int>(m_binding.classNames.size()) ? m_binding.classNames[static_cast<size_t>(cls)]
                             : onto >= 0                                                     ? m_onto.cls(onto).label
                                                                                             : "object";
    return base + " " + std::to_string(number[static_cast<size_t>(i)]);
  };
  auto label = [&](int p) { return m_onto.property(p).label; };
  auto classText = [&](int obj) {
    const int c = m_binding.ontologyClass(scene.objects[static_cast<size_t>(obj)].cls);
    return m_onto.hierarchyPath(c);
  };

  for (size_t i = 0; i < scene.objects.size(); ++i) {
    const int vocabClass = scene.objects[i].cls;
    const int c = m_binding.ontologyClass(vocabClass);
    const int obj = static_cast<int>(i);
    if (c < 0) {
      const std::string cname = vocabClass >= 0 && vocabClass < static_cast<int>(m_binding.classNames.size())
                                    ? m_binding.classNames[static_cast<size_t>(vocabClass)] : std::to_string(vocabClass);
      out.push_back({Violation::Kind::UnknownClass, -1, {obj}, {}, "class not in the ontology",
                     name(obj) + ": the class \"" + cname + "\" is not in the ontology"});
    } else if (auto bad = m_onto.incoherence(c)) {
      out.push_back({Violation::Kind::DisjointTyping, -1, {obj}, {},
                     m_onto.cls(bad->first).label + " disjoint with " + m_onto.cls(bad->second).label,
                     name(obj) + " is a " + m_onto.cls(c).label + ", which is both a " + m_onto.cls(bad->first).label +
                         " and a " + m_onto.cls(bad->second).label + ", but those classes are disjoint"});
    }
  }

  FactSet set(m_onto, scene.objects.size(), scene.triplets.size());
  for (const Triplet& t : scene.triplets) {
    const int p = m_binding.ontologyProperty(t.p);
    if (p < 0) {
      const std::string pname = t.p >= 0 && t.p < static_cast<int>(m_binding.predicateNames.size())
                                    ? m_binding.predicateNames[static_cast<size_t>(t.p)] : std::to_string(t.p);
      out.push_back({Violation::Kind::UnknownPredicate, -1, {t.s, t.o}, {}, "predicate not in the ontology",
                     name(t.s) + " " + pname + " " + name(t.o) + ": the predicate \"" + pname + "\" is not in the ontology"});
      continue;
    }
    set.add({t.s, p, t.o, true}, {}, -1);
    // Domain and range: asserted triplets only; implied ones satisfy them whenever these do, because the
    // effective axioms already include those derived through inverse and subproperty axioms.
    const int cs = m_binding.ontologyClass(scene.objects[static_cast<size_t>(t.s)].cls);
    const int co = m_binding.ontologyClass(scene.objects[static_cast<size_t>(t.o)].cls);
    const Fact fact{t.s, p, t.o, true};
    auto checkAxioms = [&](int c, int obj, const std::vector<AxiomSource>& axioms, bool isDomain) {
      if (c < 0) return;
      for (const AxiomSource& a : axioms) {
        if (m_onto.satisfies(c, a.expr)) continue;
        const char* which = isDomain ? "domain" : "range";
        std::string axiom = std::string(which) + " of " + label(p);
        std::string origin;
        if (!a.via.empty()) origin = " (from the " + std::string(a.fromRange ? "range" : "domain") + " of " + label(a.fromProperty) + ", " + a.via + ")";
        out.push_back({isDomain ? Violation::Kind::Domain : Violation::Kind::Range, p, {t.s, t.o}, {fact}, axiom,
                       name(t.s) + " " + label(p) + " " + name(t.o) + ": the " + which + " of " + label(p) + " is " +
                           m_onto.describe(a.expr) + origin + "; " + name(obj) + " is a " + classText(obj)});
        return;  // one report per side
      }
    };
    checkAxioms(cs, t.s, m_onto.property(p).domains, true);
    checkAxioms(co, t.o, m_onto.property(p).ranges, false);
  }

  saturate(set, true);
  auto factText = [&](const Fact& f) {
    return name(f.s) + " " + label(f.property) + " " + name(f.o) + (f.asserted ? "" : " (implied)");
  };

  // Characteristic checks over the closure, so that e.g. a transitive cycle that reaches a→a is caught.
  // Conflicts over the same objects found through an inverse are reported once.
  std::set<std::vector<int>> reported;
  auto report = [&](Violation v) {
    std::vector<int> key = v.objects;
    std::sort(key.begin(), key.end());
    if (!reported.insert(key).second) return;
    out.push_back(std::move(v));
  };
  auto involvesAsserted = [&](const std::vector<Fact>& facts) {
    return std::any_of(facts.begin(), facts.end(), [](const Fact& f) { return f.asserted; });
  };
  // Pass 0 reports conflicts that involve an asserted triplet; pass 1 those among implied triplets
  // only, for predicates pass 0 found nothing wrong with (otherwise they are echoes of that conflict).
  std::set<int> conflicted;
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1)
      for (const Violation& v : out) conflicted.insert(v.property);
    auto skip = [&](int p) { return pass == 1 && conflicted.count(p) > 0; };
    std::map<std::pair<int, int>, std::vector<Fact>> bySubject, byObject;
    for (const Fact& f : set.facts) {
      if (f.s == f.o) continue;
      const ObjectProperty& p = m_onto.property(f.property);
      if (p.has(Characteristic::Functional)) bySubject[{f.property, f.s}].push_back(f);
      if (p.has(Characteristic::InverseFunctional)) byObject[{f.property, f.o}].push_back(f);
    }
    for (const auto& [keyPair, facts] : bySubject) {
      const int p = keyPair.first;
      if (!m_onto.property(p).has(Characteristic::Functional) || facts.size() < 2 || skip(p)) continue;
      if ((pass == 0) != involvesAsserted(facts)) continue;
      Violation v{Violation::Kind::Functional, p, {keyPair.second}, facts, label(p) + " is functional", ""};
      std::vector<std::string> others;
      for (const Fact& f : facts) {
        v.objects.push_back(f.o);
        others.push_back(name(f.o));
      }
      v.explanation = name(keyPair.second) + " " + label(p) + " " + std::to_string(facts.size()) + " objects (" + join(others, ", ") +
                      "), but " + label(p) + " is functional: a subject has at most one";
      report(std::move(v));
    }
    for (const auto& [keyPair, facts] : byObject) {
      const int p = keyPair.first;
      if (!m_onto.property(p).has(Characteristic::InverseFunctional) || facts.size() < 2 || skip(p)) continue;
      if ((pass == 0) != involvesAsserted(facts)) continue;
      Violation v{Violation::Kind::InverseFunctional, p, {keyPair.second}, facts, label(p) + " is inverse functional", ""};
      std::vector<std::string> others;
      for (const Fact& f : facts) {
        v.objects.push_back(f.s);
        others.push_back(name(f.s));
      }
      v.explanation = join(others, ", ") + " all " + label(p) + " " + name(keyPair.second) + ", but " + label(p) +
                      " is inverse functional: an object has at most one subject";
      report(std::move(v));
    }
    for (const Fact& f : set.facts) {
      const ObjectProperty& p = m_onto.property(f.property);
      if (skip(f.property)) continue;
      if (f.s == f.o && (p.has(Characteristic::Irreflexive) || p.has(Characteristic::Asymmetric))) {
        if ((pass == 0) != f.asserted) continue;
        const bool irr = p.has(Characteristic::Irreflexive);
        report({irr ? Violation::Kind::Irreflexive : Violation::Kind::Asymmetric, f.property, {f.s}, {f},
                p.label + (irr ? " is irreflexive" : " is asymmetric"),
                factText(f) + ", but " + p.label + " is " + (irr ? "irreflexive" : "asymmetric") + ": nothing " + p.label + " itself"});
        continue;
      }
      if (!p.has(Characteristic::Asymmetric) || f.s > f.o) continue;
      const int backAt = set.find(f.o, f.property, f.s);
      if (backAt < 0) continue;
      const Fact back = set.facts[static_cast<size_t>(backAt)];
      if ((pass == 0) != (f.asserted || back.asserted)) continue;
      report({Violation::Kind::Asymmetric, f.property, {f.s, f.o}, {f, back}, p.label + " is asymmetric",
              factText(f) + " and " + factText(back) + ", but " + p.label + " is asymmetric"});
    }
  }
  // The class restrictions last: the passes above read `out` for the characteristics' echoes.
  if (m_semantics == Semantics::Restrictions && !m_onto.restrictionRules().empty()) {
    std::vector<int> classOf(scene.objects.size());
    for (size_t i = 0; i < scene.objects.size(); ++i) classOf[i] = m_binding.ontologyClass(scene.objects[i].cls);
    restrictionViolations(set, classOf, name, out);
  }
  return out;
}

// The ∀ / ≤ 0 and ≤ 1 class restrictions over the closure (a restriction reaches implied facts too: a transitive
// or chained one can break it). A Values rule is reported once per (rule, anchor, other end), an AtMostOne rule
// once per (rule, anchor), with the facts involved, asserted ones first.
void Reasoner::restrictionViolations(const FactSet& set, const std::vector<int>& classOf, const std::function<std::string(int)>& name,
                                     std::vector<Violation>& out) const {
  const std::vector<RestrictionRule>& rules = m_onto.restrictionRules();
  std::set<std::tuple<size_t, int, int>> reported;
  std::map<std::pair<size_t, int>, std::vector<std::pair<int, Fact>>> atMost;  // (rule, anchor) -> (other end, fact)
  for (const Fact& f : set.facts) {
    if (f.s == f.o) continue;
    for (size_t k = 0; k < rules.size(); ++k) {
      const RestrictionRule& rule = rules[k];
      for (int dir = 0; dir < 2; ++dir) {
        if (!RestrictionRule::has(dir == 0 ? rule.forward : rule.backward, f.property)) continue;
        const int anchor = dir == 0 ? f.s : f.o, other = dir == 0 ? f.o : f.s;
        const int anchorClass = classOf[static_cast<size_t>(anchor)], otherClass = classOf[static_cast<size_t>(other)];
        if (anchorClass < 0 || !m_onto.isSubClassOf(anchorClass, rule.cls)) continue;
        if (rule.kind == RestrictionRule::Kind::AtMostOne) {
          if (otherClass >= 0 && m_onto.ruleAdmits(rule, otherClass)) atMost[{k, anchor}].push_back({other, f});
          continue;
        }
        if (m_onto.ruleAdmits(rule, otherClass) || !reported.insert({k, anchor, other}).second) continue;
        Violation v{Violation::Kind::Restriction, f.property, {f.s, f.o}, {f}, m_onto.describe(rule), ""};
        v.explanation = name(f.s) + " " + m_onto.property(f.property).label + " " + name(f.o) + (f.asserted ? "" : " (implied)") + ": " +
                        m_onto.cls(rule.cls).label + " says " + m_onto.describe(m_onto.restrictionOf(rule)) + "; " + name(other) +
                        (otherClass >= 0 ? " is a " + m_onto.hierarchyPath(otherClass) : " is of a class the ontology does not know");
        out.push_back(std::move(v));
      }
    }
  }
  for (auto& [key, ends] : atMost) {
    std::vector<int> others;
    std::vector<Fact> facts;
    for (const auto& [other, f] : ends)
      if (std::find(others.begin(), others.end(), other) == others.end()) {
        others.push_back(other);
        facts.push_back(f);
      }
    if (others.size() < 2) continue;
    const RestrictionRule& rule = rules[key.first];
    Violation v{Violation::Kind::AtMostOne, facts.front().property, {key.second}, facts, m_onto.describe(rule), ""};
    std::vector<std::string> names;
    for (int o : others) {
      v.objects.push_back(o);
      names.push_back(name(o));
    }
    v.explanation = name(key.second) + " has " + std::to_string(others.size()) + " (" + join(names, ", ") + ") where " + m_onto.cls(rule.cls).label +
                    " says " + m_onto.describe(m_onto.restrictionOf(rule)) + ": at most one";
    out.push_back(std::move(v));
  }
}

}  // namespace ogsgg
