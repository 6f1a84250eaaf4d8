#pragma once
// OG-SGG §3.3: the domain/range tensor C[s][o][p] over an ordered class list and the ontology's
// object properties. C[s][o][p] is true iff class s satisfies every domain expression of p and o
// every range expression (closed world, as the paper). The tensor is that product, so it is stored
// as its two factors: per class, the P bits of the predicates whose domain it satisfies and the P
// bits of those whose range it does (O(classes · P) memory: 60,000 classes take 2 MB where the
// dense tensor would be 36 GB); a pair's row is dom[s] & ran[o], in O(1) for P <= 64.
// Under Semantics::Restrictions the ∀ and ≤ 0 class restrictions then clear cells (DESIGN.md "Class-local
// restrictions and property chains"): each such rule keeps the tensor classes under its class and those its filler
// admits, and a pair's row loses a rule's predicates when one end is under the class and the other not admitted.

#include <cstdint>
#include <string>
#include <vector>

#include "core/ontology/ontology.h"
#include "core/util/result.h"

namespace ogsgg {

/** Which classes index the first two axes. */
struct ClassSelection {
  enum class Kind { All, AllLoaded, Leaves, Names };  // All: the main file's own classes; AllLoaded: imports' too
  Kind kind = Kind::All;
  std::vector<std::string> names;  // Kind::Names: matched to the ontology by label, in this order

  static ClassSelection all() { return {Kind::All, {}}; }
  static ClassSelection allLoaded() { return {Kind::AllLoaded, {}}; }
  static ClassSelection leaves() { return {Kind::Leaves, {}}; }
  static ClassSelection byNames(std::vector<std::string> names) { return {Kind::Names, std::move(names)}; }
};

class ConstraintTensor {
 public:
  /** Fails if a name of a Names selection matches no class or several (all such names are listed). */
  static Result<ConstraintTensor> build(const Ontology& ontology, const ClassSelection& selection, Semantics semantics = Semantics::Restrictions);
  /** Tensor over explicit class indices (into ontology.classes()). */
  static ConstraintTensor build(const Ontology& ontology, const std::vector<int>& classes, Semantics semantics = Semantics::Restrictions);

  Semantics semantics() const { return m_semantics; }
  /** The ontology's restriction rules (indices into Ontology::restrictionRules()) that clear cell (s, o, p), with
   *  domain and range allowing it; empty when the cell is allowed or refused by domain or range. */
  std::vector<int> clearedBy(int s, int o, int p) const;
  /** Why cell (s, o, p) is false, for people: "the domain of sitting on is person; the subject is a cup", or "the
   *  class restriction ∀ hasPart.handle on drawer (kitchen.owl:12); the object is a knob"; "" when it is true. */
  std::string explain(const Ontology& ontology, int s, int o, int p) const;
  /** Number of cells that domain and range allow and a restriction clears. */
  uint64_t countCleared() const;

  int classCount() const { return static_cast<int>(m_classes.size()); }
  int predicateCount() const { return m_predicates; }
  /** Ontology class index of tensor axis position i. */
  int ontologyClass(int i) const { return m_classes.at(static_cast<size_t>(i)); }
  const std::vector<int>& ontologyClasses() const { return m_classes; }

  bool allowed(int s, int o, int p) const { return (rowWord(s, o, static_cast<size_t>(p) >> 6) >> (p & 63)) & 1u; }
  /** Bit p of the result is C[s][o][p]. Precondition: predicateCount() <= 64. */
  uint64_t row(int s, int o) const;
  /** Any P: the row as words, bit p of word p/64. */
  std::vector<uint64_t> rowWords(int s, int o) const;
  /** Word w of that row, without a vector; w < rowWordCount(). */
  uint64_t rowWord(int s, int o, size_t w) const {
    const uint64_t base = domainWord(s, w) & rangeWord(o, w);
    return m_rules.empty() || !base ? base : base & ~clearedWord(s, o, w);
  }
  size_t rowWordCount() const { return words(); }
  /** Word w of class s's domain bits (the predicates whose domain it satisfies), and of its range bits: every
   *  allowed cell is in their product (restrictions clear some of it). */
  uint64_t domainBits(int s, size_t w) const { return domainWord(s, w); }
  uint64_t rangeBits(int o, size_t w) const { return rangeWord(o, w); }

  /** Number of true cells. */
  uint64_t countAllowed() const;
  size_t storageBytes() const { return (m_domain.size() + m_range.size()) * sizeof(uint64_t); }
  uint64_t cellCount() const { return static_cast<uint64_t>(classCount()) * classCount() * m_predicates; }

  /** The tensor as a C-order byte array [classes][classes][predicates], for .npy export. */
  std::vector<uint8_t> toBytes() const;
  /** The same bytes into `out`, which must hold cellCount() bytes (every one is written). */
  void writeBytes(uint8_t* out) const;
  /** Subject s's cells [o][p] as bytes (0/1) into `out`, which holds classCount() · predicateCount() bytes. */
  void writeSubjectBytes(int s, uint8_t* out) const;

 private:
  size_t words() const { return (static_cast<size_t>(m_predicates) + 63) / 64; }
  uint64_t domainWord(int s, size_t w) const { return m_domain[static_cast<size_t>(s) * words() + w]; }
  uint64_t rangeWord(int o, size_t w) const { return m_range[static_cast<size_t>(o) * words() + w]; }
  // One ∀ / ≤ 0 rule over the tensor's classes.
  struct Rule {
    int rule = -1;                        // index into Ontology::restrictionRules()
    std::vector<uint64_t> forward, backward;  // predicate words
    std::vector<uint64_t> admitted;       // tensor classes the other end may be
  };
  uint64_t clearedWord(int s, int o, size_t w) const;
  void addRestrictions(const Ontology& ontology, const std::vector<std::vector<uint64_t>>& fillers);
  static bool admitted(const Rule& r, int i) { return (r.admitted[static_cast<size_t>(i) >> 6] >> (i & 63)) & 1u; }
  std::vector<int> m_classes;
  int m_predicates = 0;
  Semantics m_semantics = Semantics::Restrictions;
  std::vector<Rule> m_rules;
  std::vector<uint32_t> m_underStart;  // per tensor class + 1: where its rules (the classes above it state) start in m_under
  std::vector<uint32_t> m_under;
  std::vector<uint64_t> m_domain, m_range;  // per tensor class, words() words of predicate bits
};

}  // namespace ogsgg
