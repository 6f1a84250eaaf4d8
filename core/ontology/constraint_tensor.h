#pragma once
// OG-SGG §3.3: the domain/range tensor C[s][o][p] over an ordered class list and the ontology's
// object properties. C[s][o][p] is true iff class s satisfies every domain expression of p and o
// every range expression (closed world, as the paper). Stored packed, one bit per cell; a pair's
// P-bit row is read in O(1) for P <= 64.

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
  static Result<ConstraintTensor> build(const Ontology& ontology, const ClassSelection& selection);
  /** Tensor over explicit class indices (into ontology.classes()). */
  static ConstraintTensor build(const Ontology& ontology, const std::vector<int>& classes);

  int classCount() const { return static_cast<int>(m_classes.size()); }
  int predicateCount() const { return m_predicates; }
  /** Ontology class index of tensor axis position i. */
  int ontologyClass(int i) const { return m_classes.at(static_cast<size_t>(i)); }
  const std::vector<int>& ontologyClasses() const { return m_classes; }

  bool allowed(int s, int o, int p) const {
    const uint64_t bit = cellIndex(s, o) + static_cast<uint64_t>(p);
    return (m_bits[bit >> 6] >> (bit & 63)) & 1u;
  }
  /** Bit p of the result is C[s][o][p]. Precondition: predicateCount() <= 64. */
  uint64_t row(int s, int o) const;
  /** Any P: the row as words, bit p of word p/64. */
  std::vector<uint64_t> rowWords(int s, int o) const;

  /** Number of true cells. */
  uint64_t countAllowed() const;
  size_t storageBytes() const { return m_bits.size() * sizeof(uint64_t); }
  uint64_t cellCount() const { return static_cast<uint64_t>(classCount()) * classCount() * m_predicates; }

  /** The tensor as a C-order byte array [classes][classes][predicates], for .npy export. */
  std::vector<uint8_t> toBytes() const;
  /** The same bytes into `out`, which must hold cellCount() bytes (every one is written). */
  void writeBytes(uint8_t* out) const;

 private:
  /** Writes the true cells' bytes (1) into `out`, which holds cellCount() zero bytes. */
  void spreadBits(uint8_t* out) const;
  uint64_t cellIndex(int s, int o) const {
    return (static_cast<uint64_t>(s) * m_classes.size() + static_cast<uint64_t>(o)) * static_cast<uint64_t>(m_predicates);
  }
  std::vector<int> m_classes;
  int m_predicates = 0;
  std::vector<uint64_t> m_bits;  // one spare word so row() may read two words at the end
};

}  // namespace ogsgg
