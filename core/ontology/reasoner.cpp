#include "core/ontology/reasoner.h"

#include <algorithm>
#include <map>
#include <set>
#include <unordered_map>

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
  }
  return "?";
}

// Facts with provenance and the two indices the transitive rule needs.
struct Reasoner::FactSet {
  std::vector<Fact> facts;
  std::vector<std::string> rule;  // per fact: "" if asserted
  std::vector<int> from;          // per fact: index of the fact it came from, -1 if asserted
  std::unordered_map<uint64_t, int> index;
  std::unordered_map<uint64_t, std::vector<int>> bySubject, byObject;  // key (property, object) -> other end

  static uint64_t key(int s, int p, int o) {
    return (static_cast<uint64_t>(static_cast<uint32_t>(p)) << 42) ^ (static_cast<uint64_t>(static_cast<uint32_t>(s)) << 21) ^
           static_cast<uint64_t>(static_cast<uint32_t>(o));
  }
  static uint64_t pairKey(int p, int x) { return (static_cast<uint64_t>(static_cast<uint32_t>(p)) << 32) | static_cast<uint32_t>(x); }

  bool add(Fact f, std::string why, int source) {
    if (!index.emplace(key(f.s, f.property, f.o), static_cast<int>(facts.size())).second) return false;
    bySubject[pairKey(f.property, f.s)].push_back(f.o);
    byObject[pairKey(f.property, f.o)].push_back(f.s);
    facts.push_back(f);
    rule.push_back(std::move(why));
    from.push_back(source);
    return true;
  }
};

Reasoner::Reasoner(const Ontology& ontology, SceneBinding binding) : m_onto(ontology), m_binding(std::move(binding)) {}

std::string Reasoner::objectName(const SceneGraph& scene, int object) const {
  const int cls = scene.objects.at(static_cast<size_t>(object)).cls;
  int number = 0;
  for (int i = 0; i <= object; ++i)
    if (scene.objects[static_cast<size_t>(i)].cls == cls) ++number;
  const int onto = m_binding.ontologyClass(cls);
  const std::string name = cls >= 0 && cls < static_cast<int>(m_binding.classNames.size()) ? m_binding.classNames[static_cast<size_t>(cls)]
                           : onto >= 0                                                     ? m_onto.cls(onto).label
                                                                                           : "object";
  return name + " " + std::to_string(number);
}

// OG-SGG §3.2 augmentation, to a fixpoint: symmetric p(a,b) -> p(b,a); p inverseOf q: p(a,b) -> q(b,a);
// transitive p(a,b), p(b,c) -> p(a,c); p subPropertyOf q: p(a,b) -> q(a,b). Facts of properties the
// vocabulary lacks are kept while saturating, so chains through them still yield what it has.
void Reasoner::saturate(FactSet& set) const {
  for (size_t next = 0; next < set.facts.size(); ++next) {
    const Fact f = set.facts[next];
    const ObjectProperty& p = m_onto.property(f.property);
    const int src = static_cast<int>(next);
    if (p.has(Characteristic::Symmetric)) set.add({f.o, f.property, f.s, false}, "symmetric", src);
    for (int q : p.inverses) set.add({f.o, q, f.s, false}, "inverse of " + p.label, src);
    for (int q : p.superProperties) set.add({f.s, q, f.o, false}, "subproperty of " + m_onto.property(q).label, src);
    if (p.has(Characteristic::Transitive)) {
      // Copy: add() may grow the vectors being walked.
      const auto after = set.bySubject[FactSet::pairKey(f.property, f.o)];
      for (int c : after) set.add({f.s, f.property, c, false}, "transitive", src);
      const auto before = set.byObject[FactSet::pairKey(f.property, f.s)];
      for (int a : before) set.add({a, f.property, f.o, false}, "transitive", src);
    }
  }
}

SceneGraph Reasoner::closure(const SceneGraph& scene, const ClosureOptions& options, std::vector<Implication>* implied) const {
  FactSet set;
  for (const Triplet& t : scene.triplets) {
    const int p = m_binding.ontologyProperty(t.p);
    if (p >= 0) set.add({t.s, p, t.o, true}, "", -1);
  }
  saturate(set);
  SceneGraph out = scene;
  for (size_t i = 0; i < set.facts.size(); ++i) {
    const Fact& f = set.facts[i];
    if (f.asserted) continue;
    const int vocabPredicate = m_binding.predicateOf[static_cast<size_t>(f.property)];
    if (vocabPredicate < 0) continue;
    if (f.s == f.o && !(options.reflexiveLoops && m_onto.property(f.property).has(Characteristic::Reflexive))) continue;
    const Triplet t{f.s, vocabPredicate, f.o};
    if (!out.addTriplet(t)) continue;
    if (implied) implied->push_back({t, set.rule[i], set.facts[static_cast<size_t>(set.from[i])]});
  }
  return out;
}

std::vector<Violation> Reasoner::violations(const SceneGraph& scene) const {
  std::vector<Violation> out;
  auto name = [&](int i) { return objectName(scene, i); };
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

  FactSet set;
  for (const Triplet& t : scene.triplets) {
    const int p = m_binding.ontologyProperty(t.p);
    if (p < 0) {
      const std::string pname = t.p >= 0 && t.p < static_cast<int>(m_binding.predicateNames.size())
                                    ? m_binding.predicateNames[static_cast<size_t>(t.p)] : std::to_string(t.p);
      out.push_back({Violation::Kind::UnknownPredicate, -1, {t.s, t.o}, {}, "predicate not in the ontology",
                     name(t.s) + " " + pname + " " + name(t.o) + ": the predicate \"" + pname + "\" is not in the ontology"});
      continue;
    }
    set.add({t.s, p, t.o, true}, "", -1);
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

  saturate(set);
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
      bySubject[{f.property, f.s}].push_back(f);
      byObject[{f.property, f.o}].push_back(f);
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
      auto it = set.index.find(FactSet::key(f.o, f.property, f.s));
      if (it == set.index.end()) continue;
      const Fact back = set.facts[static_cast<size_t>(it->second)];
      if ((pass == 0) != (f.asserted || back.asserted)) continue;
      report({Violation::Kind::Asymmetric, f.property, {f.s, f.o}, {f, back}, p.label + " is asymmetric",
              factText(f) + " and " + factText(back) + ", but " + p.label + " is asymmetric"});
    }
  }
  return out;
}

}  // namespace ogsgg
