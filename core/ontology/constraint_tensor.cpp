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

Result<ConstraintTensor> ConstraintTensor::build(const Ontology& ontology, const ClassSelection& selection) {
  switch (selection.kind) {
    case ClassSelection::Kind::All: return build(ontology, ontology.ownClasses());
    case ClassSelection::Kind::AllLoaded: return build(ontology, ontology.declaredClasses());
    case ClassSelection::Kind::Leaves: return build(ontology, ontology.leafClasses());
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
  return build(ontology, classes);
}

ConstraintTensor ConstraintTensor::build(const Ontology& ontology, const std::vector<int>& classes) {
  ConstraintTensor t;
  t.m_classes = classes;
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
      const size_t at = static_cast<size_t>(i) * W + (static_cast<size_t>(k) >> 6);
      if (test(d, c)) t.m_domain[at] |= bit;
      if (test(r, c)) t.m_range[at] |= bit;
    }
  }
  return t;
}

uint64_t ConstraintTensor::row(int s, int o) const { return domainWord(s, 0) & rangeWord(o, 0); }

std::vector<uint64_t> ConstraintTensor::rowWords(int s, int o) const {
  std::vector<uint64_t> out(words(), 0);
  for (size_t w = 0; w < out.size(); ++w) out[w] = domainWord(s, w) & rangeWord(o, w);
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
  return total;
}

void ConstraintTensor::writeSubjectBytes(int s, uint8_t* out) const {
  const size_t n = m_classes.size(), P = static_cast<size_t>(m_predicates), W = words();
  std::memset(out, 0, n * P);
  bool any = false;
  for (size_t w = 0; w < W; ++w) any = any || domainWord(s, w);
  if (!any) return;
  for (size_t o = 0; o < n; ++o)
    for (size_t w = 0; w < W; ++w)
      for (uint64_t bits = domainWord(s, w) & rangeWord(static_cast<int>(o), w); bits; bits &= bits - 1)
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
