#include "core/ontology/constraint_tensor.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <unordered_map>

#include "core/util/text.h"

namespace ogsgg {
namespace {

using Bits = std::vector<uint64_t>;

// Evaluates a class expression for every class of the ontology at once, as a bitset: the tensor's
// cost is then one pass over the expression tree per axiom, not one per class.
class ExprEvaluator {
 public:
  explicit ExprEvaluator(const Ontology& onto) : m_onto(onto), m_words((static_cast<size_t>(onto.classCount()) + 63) / 64) {}

  Bits eval(ExprId e) const {
    const ClassExpression& x = m_onto.expr(e);
    switch (x.kind) {
      case ClassExpression::Kind::Thing: return full();
      case ClassExpression::Kind::Nothing: return Bits(m_words, 0);
      case ClassExpression::Kind::Named: return descendants(x.cls);
      case ClassExpression::Kind::Union: {
        Bits out(m_words, 0);
        for (ExprId o : x.operands) {
          const Bits b = eval(o);
          for (size_t i = 0; i < m_words; ++i) out[i] |= b[i];
        }
        return out;
      }
      case ClassExpression::Kind::Intersection: {
        Bits out = full();
        for (ExprId o : x.operands) {
          const Bits b = eval(o);
          for (size_t i = 0; i < m_words; ++i) out[i] &= b[i];
        }
        return out;
      }
      case ClassExpression::Kind::Complement: {
        Bits out = eval(x.operands.at(0));
        for (uint64_t& w : out) w = ~w;
        return out;  // bits past the last class are never read
      }
    }
    return Bits(m_words, 0);
  }

  Bits evalAll(const std::vector<AxiomSource>& axioms) const {
    Bits out = full();
    for (const AxiomSource& a : axioms) {
      const Bits b = eval(a.expr);
      for (size_t i = 0; i < m_words; ++i) out[i] &= b[i];
    }
    return out;
  }

 private:
  Bits full() const { return Bits(m_words, ~uint64_t{0}); }
  // The classes under `a` (itself included), computed for the classes the axioms name only: a table for every
  // class would be classes² bits (450 MB for 60,000 classes).
  const Bits& descendants(int a) const {
    auto [it, added] = m_descendants.try_emplace(a);
    if (added) {
      it->second.assign(m_words, 0);
      for (int c = 0; c < m_onto.classCount(); ++c)
        if (m_onto.isSubClassOf(c, a)) it->second[static_cast<size_t>(c) >> 6] |= uint64_t{1} << (c & 63);
    }
    return it->second;
  }
  const Ontology& m_onto;
  size_t m_words;
  mutable std::unordered_map<int, Bits> m_descendants;
};

bool test(const Bits& b, int i) { return (b[static_cast<size_t>(i) >> 6] >> (i & 63)) & 1u; }

}  // namespace

Result<ConstraintTensor> ConstraintTensor::build(const Ontology& ontology, const ClassSelection& selection, Semantics semantics) {
  switch (selection.kind) {
    case ClassSelection::Kind::All: return build(ontology, ontology.ownClasses(), semantics);
    case ClassSelection::Kind::AllLoaded: return build(ontology, ontology.declaredClasses(), semantics);
    case ClassSelection::Kind::Leaves: return build(ontology, ontology.leafClasses(), semantics);
    case ClassSelection::Kind::Names: break;
  }
  std::vector<int> classes;
  std::vector<std::string> missing, ambiguous;
  const std::vector<NameMatch> matches = ontology.matchClasses(selection.names);
  for (size_t i = 0; i < selection.names.size(); ++i) {
    const std::string& name = selection.names[i];
    const NameMatch& m = matches[i];
    if (m.ok()) {
      classes.push_back(m.index);
    } else if (m.candidates.empty()) {
      missing.push_back("\"" + name + "\"");
    } else {
      std::vector<std::string> iris;
      for (int c : m.candidates) iris.push_back("<" + ontology.cls(c).iri + ">");
      ambiguous.push_back("\"" + name + "\" (" + join(iris, ", ") + ")");
    }
  }
  if (!missing.empty() || !ambiguous.empty()) {
    std::string message;
    if (!missing.empty()) message += "no ontology class has the label of " + join(missing, ", ");
    if (!ambiguous.empty()) message += std::string(message.empty() ? "" : "; ") + "ambiguous class names " + join(ambiguous, ", ");
    return makeError(message);
  }
  return build(ontology, classes, semantics);
}

ConstraintTensor ConstraintTensor::build(const Ontology& ontology, const std::vector<int>& classes, Semantics semantics) {
  ConstraintTensor t;
  t.m_classes = classes;
  t.m_semantics = semantics;
  t.m_predicates = ontology.propertyCount();
  const int n = t.classCount(), p = t.m_predicates;
  const size_t W = t.words();
  // Per class, the predicates whose domain (range) it satisfies; C[s][o] = dom[s] & ran[o].
  t.m_domain.assign(static_cast<size_t>(n) * W, 0);
  t.m_range.assign(static_cast<size_t>(n) * W, 0);
  ExprEvaluator eval(ontology);
  for (int k = 0; k < p; ++k) {
    const Bits d = eval.evalAll(ontology.property(k).domains);
    const Bits r = eval.evalAll(ontology.property(k).ranges);
    const uint64_t bit = uint64_t{1} << (k & 63);
    for (int i = 0; i < n; ++i) {
      const int c = classes[static_cast<size_t>(i)];
      if (c < 0) continue;  // a name the ontology does not know: no domain, no range, nothing allowed
      const size_t at = static_cast<size_t>(i) * W + (static_cast<size_t>(k) >> 6);
      if (test(d, c)) t.m_domain[at] |= bit;
      if (test(r, c)) t.m_range[at] |= bit;
    }
  }
  if (semantics == Semantics::Restrictions && !ontology.restrictionRules().empty()) {
    std::vector<Bits> fillers;  // per rule, the classes its filler holds (evaluated once for all classes)
    for (const RestrictionRule& rule : ontology.restrictionRules())
      fillers.push_back(rule.kind == RestrictionRule::Kind::Values && rule.filler >= 0 ? eval.eval(rule.filler) : Bits{});
    t.addRestrictions(ontology, fillers);
  }
  return t;
}

void ConstraintTensor::addRestrictions(const Ontology& ontology, const std::vector<std::vector<uint64_t>>& fillers) {
  const int n = classCount();
  const size_t W = words(), classWords = (static_cast<size_t>(n) + 63) / 64;
  std::vector<std::vector<uint32_t>> under(static_cast<size_t>(n));
  const std::vector<RestrictionRule>& rules = ontology.restrictionRules();
  for (size_t k = 0; k < rules.size(); ++k) {
    const RestrictionRule& rule = rules[k];
    if (rule.kind != RestrictionRule::Kind::Values) continue;
    Rule r;
    r.rule = static_cast<int>(k);
    r.forward.assign(W, 0);
    r.backward.assign(W, 0);
    for (size_t w = 0; w < W && w < rule.forward.size(); ++w) {
      r.forward[w] = rule.forward[w];
      r.backward[w] = rule.backward[w];
    }
    // The other end may be a class the filler admits (its negation for ≤ 0 p.D; nothing for ≤ 0 p).
    const Bits& fill = fillers[k];
    r.admitted.assign(classWords, 0);
    bool anyUnder = false;
    for (int i = 0; i < n; ++i) {
      const int c = m_classes[static_cast<size_t>(i)];
      if (c < 0) continue;
      if (rule.filler >= 0 && test(fill, c) != rule.negated) r.admitted[static_cast<size_t>(i) >> 6] |= uint64_t{1} << (i & 63);
      if (ontology.isSubClassOf(c, rule.cls)) {
        under[static_cast<size_t>(i)].push_back(static_cast<uint32_t>(m_rules.size()));
        anyUnder = true;
      }
    }
    if (anyUnder) m_rules.push_back(std::move(r));
  }
  if (m_rules.empty()) return;
  m_underStart.assign(static_cast<size_t>(n) + 1, 0);
  for (int i = 0; i < n; ++i) m_underStart[static_cast<size_t>(i) + 1] = m_underStart[static_cast<size_t>(i)] + static_cast<uint32_t>(under[static_cast<size_t>(i)].size());
  m_under.reserve(m_underStart.back());
  for (const auto& u : under) m_under.insert(m_under.end(), u.begin(), u.end());
}

uint64_t ConstraintTensor::clearedWord(int s, int o, size_t w) const {
  uint64_t cleared = 0;
  for (uint32_t k = m_underStart[static_cast<size_t>(s)]; k < m_underStart[static_cast<size_t>(s) + 1]; ++k) {
    const Rule& r = m_rules[m_under[k]];
    if (r.forward[w] && !admitted(r, o)) cleared |= r.forward[w];
  }
  for (uint32_t k = m_underStart[static_cast<size_t>(o)]; k < m_underStart[static_cast<size_t>(o) + 1]; ++k) {
    const Rule& r = m_rules[m_under[k]];
    if (r.backward[w] && !admitted(r, s)) cleared |= r.backward[w];
  }
  return cleared;
}

std::vector<int> ConstraintTensor::clearedBy(int s, int o, int p) const {
  std::vector<int> out;
  const size_t w = static_cast<size_t>(p) >> 6;
  const uint64_t bit = uint64_t{1} << (p & 63);
  if (m_rules.empty() || !(domainWord(s, w) & rangeWord(o, w) & bit)) return out;
  auto add = [&](int rule) {
    if (std::find(out.begin(), out.end(), rule) == out.end()) out.push_back(rule);
  };
  for (uint32_t k = m_underStart[static_cast<size_t>(s)]; k < m_underStart[static_cast<size_t>(s) + 1]; ++k) {
    const Rule& r = m_rules[m_under[k]];
    if ((r.forward[w] & bit) && !admitted(r, o)) add(r.rule);
  }
  for (uint32_t k = m_underStart[static_cast<size_t>(o)]; k < m_underStart[static_cast<size_t>(o) + 1]; ++k) {
    const Rule& r = m_rules[m_under[k]];
    if ((r.backward[w] & bit) && !admitted(r, s)) add(r.rule);
  }
  return out;
}

std::string ConstraintTensor::explain(const Ontology& onto, int s, int o, int p) const {
  if (allowed(s, o, p)) return "";
  const ObjectProperty& prop = onto.property(p);
  const int sc = ontologyClass(s), oc = ontologyClass(o);
  if (!onto.satisfiesAll(sc, prop.domains))
    return "the domain of " + prop.label + " is " + onto.describe(prop.domains) + "; the subject is a " + onto.cls(sc).label;
  if (!onto.satisfiesAll(oc, prop.ranges))
    return "the range of " + prop.label + " is " + onto.describe(prop.ranges) + "; the object is a " + onto.cls(oc).label;
  const std::vector<int> rules = clearedBy(s, o, p);
  if (rules.empty()) return "not allowed";
  std::vector<std::string> why;
  for (int k : rules) {
    const RestrictionRule& rule = onto.restrictionRules()[static_cast<size_t>(k)];
    const bool subjectAnchor = RestrictionRule::has(rule.forward, p) && onto.isSubClassOf(sc, rule.cls);
    why.push_back("the class restriction " + onto.describe(rule) + "; the " +
                  (subjectAnchor ? "object is a " + onto.cls(oc).label : "subject is a " + onto.cls(sc).label));
  }
  return join(why, "; and ");
}

uint64_t ConstraintTensor::countCleared() const {
  if (m_rules.empty()) return 0;
  // Only a pair with an end under a restricted class can lose cells.
  uint64_t cleared = 0;
  const int n = classCount();
  const size_t W = words();
  auto hasRules = [&](int i) { return m_underStart[static_cast<size_t>(i)] != m_underStart[static_cast<size_t>(i) + 1]; };
  for (int s = 0; s < n; ++s) {
    const bool sRules = hasRules(s);
    for (int o = 0; o < n; ++o) {
      if (!sRules && !hasRules(o)) continue;
      for (size_t w = 0; w < W; ++w) {
        const uint64_t base = domainWord(s, w) & rangeWord(o, w);
        if (base) cleared += static_cast<uint64_t>(std::popcount(base & clearedWord(s, o, w)));
      }
    }
  }
  return cleared;
}

uint64_t ConstraintTensor::row(int s, int o) const { return rowWord(s, o, 0); }

std::vector<uint64_t> ConstraintTensor::rowWords(int s, int o) const {
  std::vector<uint64_t> out(words(), 0);
  for (size_t w = 0; w < out.size(); ++w) out[w] = rowWord(s, o, w);
  return out;
}

uint64_t ConstraintTensor::countAllowed() const {
  // Σ_p |{s : p ∈ dom[s]}| · |{o : p ∈ ran[o]}|.
  uint64_t total = 0;
  const int n = classCount();
  for (int p = 0; p < m_predicates; ++p) {
    uint64_t subjects = 0, objects = 0;
    const size_t w = static_cast<size_t>(p) >> 6;
    for (int c = 0; c < n; ++c) {
      subjects += (domainWord(c, w) >> (p & 63)) & 1u;
      objects += (rangeWord(c, w) >> (p & 63)) & 1u;
    }
    total += subjects * objects;
  }
  return total - countCleared();
}

void ConstraintTensor::writeSubjectBytes(int s, uint8_t* out) const {
  const size_t n = m_classes.size(), P = static_cast<size_t>(m_predicates), W = words();
  std::memset(out, 0, n * P);
  bool any = false;
  for (size_t w = 0; w < W; ++w) any = any || domainWord(s, w);
  if (!any) return;
  for (size_t o = 0; o < n; ++o)
    for (size_t w = 0; w < W; ++w)
      for (uint64_t bits = rowWord(s, static_cast<int>(o), w); bits; bits &= bits - 1)
        out[o * P + w * 64 + static_cast<size_t>(std::countr_zero(bits))] = 1;
}

void ConstraintTensor::writeBytes(uint8_t* out) const {
  const size_t stride = m_classes.size() * static_cast<size_t>(m_predicates);
  for (int s = 0; s < classCount(); ++s) writeSubjectBytes(s, out + static_cast<size_t>(s) * stride);
}

std::vector<uint8_t> ConstraintTensor::toBytes() const {
  std::vector<uint8_t> out(cellCount());
  writeBytes(out.data());
  return out;
}

}  // namespace ogsgg
