#include "core/ontology/constraint_tensor.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

#include "core/util/text.h"

namespace ogsgg {
namespace {

using Bits = std::vector<uint64_t>;

// Evaluates a class expression for every class of the ontology at once, as a bitset: the tensor's
// cost is then one pass over the expression tree per axiom, not one per class.
class ExprEvaluator {
 public:
  explicit ExprEvaluator(const Ontology& onto) : m_onto(onto), m_words((static_cast<size_t>(onto.classCount()) + 63) / 64) {
    m_descendants.assign(static_cast<size_t>(onto.classCount()), Bits(m_words, 0));
    for (int c = 0; c < onto.classCount(); ++c)
      for (int a = 0; a < onto.classCount(); ++a)
        if (onto.isSubClassOf(c, a)) m_descendants[static_cast<size_t>(a)][static_cast<size_t>(c) >> 6] |= uint64_t{1} << (c & 63);
  }

  Bits eval(ExprId e) const {
    const ClassExpression& x = m_onto.expr(e);
    switch (x.kind) {
      case ClassExpression::Kind::Thing: return full();
      case ClassExpression::Kind::Nothing: return Bits(m_words, 0);
      case ClassExpression::Kind::Named: return m_descendants[static_cast<size_t>(x.cls)];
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
  const Ontology& m_onto;
  size_t m_words;
  std::vector<Bits> m_descendants;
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
  t.m_bits.assign((t.cellCount() + 63) / 64 + 1, 0);

  // Per class, the predicates whose domain (range) it satisfies; C[s][o] = dom[s] & ran[o].
  const size_t predWords = (static_cast<size_t>(p) + 63) / 64;
  std::vector<Bits> dom(static_cast<size_t>(n), Bits(predWords, 0)), ran(static_cast<size_t>(n), Bits(predWords, 0));
  ExprEvaluator eval(ontology);
  for (int k = 0; k < p; ++k) {
    const Bits d = eval.evalAll(ontology.property(k).domains);
    const Bits r = eval.evalAll(ontology.property(k).ranges);
    for (int i = 0; i < n; ++i) {
      const int c = classes[static_cast<size_t>(i)];
      if (test(d, c)) dom[static_cast<size_t>(i)][static_cast<size_t>(k) >> 6] |= uint64_t{1} << (k & 63);
      if (test(r, c)) ran[static_cast<size_t>(i)][static_cast<size_t>(k) >> 6] |= uint64_t{1} << (k & 63);
    }
  }
  // Write each pair's P bits at its packed offset; rows straddle word boundaries.
  for (int s = 0; s < n; ++s) {
    for (int o = 0; o < n; ++o) {
      const uint64_t base = t.cellIndex(s, o);
      for (size_t w = 0; w < predWords; ++w) {
        uint64_t bits = dom[static_cast<size_t>(s)][w] & ran[static_cast<size_t>(o)][w];
        if (!bits) continue;
        const uint64_t at = base + w * 64;
        const size_t word = at >> 6;
        const unsigned shift = at & 63;
        t.m_bits[word] |= bits << shift;
        if (shift) t.m_bits[word + 1] |= bits >> (64 - shift);
      }
    }
  }
  return t;
}

uint64_t ConstraintTensor::row(int s, int o) const {
  const uint64_t at = cellIndex(s, o);
  const size_t word = at >> 6;
  const unsigned shift = at & 63;
  uint64_t bits = m_bits[word] >> shift;
  if (shift) bits |= m_bits[word + 1] << (64 - shift);
  return m_predicates >= 64 ? bits : bits & ((uint64_t{1} << m_predicates) - 1);
}

std::vector<uint64_t> ConstraintTensor::rowWords(int s, int o) const {
  std::vector<uint64_t> out((static_cast<size_t>(m_predicates) + 63) / 64, 0);
  for (int p = 0; p < m_predicates; ++p)
    if (allowed(s, o, p)) out[static_cast<size_t>(p) >> 6] |= uint64_t{1} << (p & 63);
  return out;
}

uint64_t ConstraintTensor::countAllowed() const {
  uint64_t total = 0;
  for (uint64_t w : m_bits) total += static_cast<uint64_t>(std::popcount(w));
  return total;
}

void ConstraintTensor::spreadBits(uint8_t* out) const {
  // Cell i of the C-order array is bit i of the packed storage: each non-zero byte of bits becomes
  // eight bytes at once (a 2,000 x 2,000 x 50 tensor is 200 M cells).
  static const auto spread = [] {
    std::array<uint64_t, 256> table{};
    for (unsigned b = 0; b < 256; ++b)
      for (unsigned bit = 0; bit < 8; ++bit)
        if (b & (1u << bit)) table[b] |= uint64_t{1} << (8 * bit);  // little-endian: byte `bit` holds 1
    return table;
  }();
  static_assert(std::endian::native == std::endian::little, "the byte spreading assumes a little-endian machine");
  const uint64_t cells = cellCount();
  for (uint64_t w = 0; w * 64 < cells; ++w) {
    const uint64_t bits = m_bits[w];
    if (!bits) continue;
    for (unsigned byte = 0; byte < 8; ++byte) {
      const uint64_t at = w * 64 + byte * 8;
      if (at >= cells) break;
      const uint8_t chunk = static_cast<uint8_t>(bits >> (8 * byte));
      if (!chunk) continue;
      const uint64_t v = spread[chunk];
      std::memcpy(out + at, &v, static_cast<size_t>(std::min<uint64_t>(8, cells - at)));  // little-endian: low bytes first
    }
  }
}

void ConstraintTensor::writeBytes(uint8_t* out) const {
  std::memset(out, 0, static_cast<size_t>(cellCount()));
  spreadBits(out);
}

std::vector<uint8_t> ConstraintTensor::toBytes() const {
  std::vector<uint8_t> out(cellCount());  // already zero
  spreadBits(out.data());
  return out;
}

}  // namespace ogsgg

