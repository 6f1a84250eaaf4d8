#pragma once
// What agreement and merge share (internal to core/curate): several annotators' datasets on one vocabulary, image by
// image; the ontology's inverse, symmetric and sub-property axioms over that vocabulary (the closure of a set of
// statements, the graded distance of two predicates); one pair of annotators compared on one image; and one image's
// objects of every annotator grouped into the same things.

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "core/curate/agreement.h"
#include "core/curate/vocabulary_axioms.h"

namespace ogsgg {

struct JointAnnotations {
  std::vector<std::string> names;  // the annotators
  Vocabulary classes, predicates;  // every annotator's names, in the order they first appear
  std::vector<Dataset> datasets;   // per annotator, on those vocabularies
  std::vector<std::string> imageIds;                     // every image, in the order it first appears
  std::vector<std::vector<const SceneGraph*>> byImage;   // [image][annotator]: their annotation, or null
};
Result<JointAnnotations> joinAnnotations(const std::vector<AnnotatorDataset>& annotators);

/** A set of triplets as a sorted vector: the sets here are an image's (tens), where a tree's allocations cost more. */
class Statements {
 public:
  using const_iterator = std::vector<Triplet>::const_iterator;
  std::pair<const_iterator, bool> insert(const Triplet& t) {
    auto it = std::lower_bound(m_v.begin(), m_v.end(), t);
    if (it != m_v.end() && *it == t) return {it, false};
    return {m_v.insert(it, t), true};
  }
  template <class It>
  void insert(It first, It last) {
    m_v.insert(m_v.end(), first, last);
    std::sort(m_v.begin(), m_v.end());
    m_v.erase(std::unique(m_v.begin(), m_v.end()), m_v.end());
  }
  size_t count(const Triplet& t) const { return std::binary_search(m_v.begin(), m_v.end(), t) ? 1 : 0; }
  const_iterator lower_bound(const Triplet& t) const { return std::lower_bound(m_v.begin(), m_v.end(), t); }
  const_iterator begin() const { return m_v.begin(); }
  const_iterator end() const { return m_v.end(); }
  size_t size() const { return m_v.size(); }
  bool empty() const { return m_v.empty(); }

 private:
  std::vector<Triplet> m_v;
};

class PredicateAxioms {
 public:
  PredicateAxioms(const Ontology& ontology, const Vocabulary& classes, const Vocabulary& predicates, Semantics semantics);
  /** The statements with everything the axioms imply of them: the other way round (inverse, symmetric) and every
      super-property, to a fixed point. */
  Statements close(const Statements& s) const;
  /** What one statement implies, itself included. */
  Statements close(const Triplet& t) const;
  /** 0 for the same predicate, ½ when one is a (transitive) sub-property of the other, 1 otherwise. */
  double distance(int p, int q) const;
  /** A candidate triplet of the classes: one C does not refuse (unknown names are never refused). */
  bool candidate(int cs, int co, int p) const { return !m_vocabulary.refuses(cs, co, p); }

 private:
  VocabularyAxioms m_vocabulary;
  std::vector<int> m_restated;                 // the same fact the other way round, or −1
  std::vector<std::vector<int>> m_ancestors;   // transitive super-properties within the vocabulary
  // What (s, p, o) implies, p by p: (q, swapped) for (s, q, o) or (o, q, s), itself included. Each axiom here derives a
  // statement from one statement, so a set's closure is the union of its members'.
  std::vector<std::vector<std::pair<int, bool>>> m_forms;
};

/** Two annotators' counts on one image (PairAgreement's, before the ratios). */
struct PairCounts {
  size_t boxesA = 0, boxesB = 0, matched = 0;
  double iouSum = 0;
  std::vector<std::pair<int, int>> classes;  // the classes of the boxes matched without regard to class
  size_t tripletsA = 0, tripletsB = 0, agreedA = 0, agreedB = 0, impliedA = 0, impliedB = 0;
  void add(const PairCounts& o);
  double boxF1() const;
  double tripletF1(bool implied) const;
};
PairCounts comparePair(const SceneGraph& a, const SceneGraph& b, const PredicateAxioms& axioms, double iou, bool classAware);

/** One image's objects grouped across annotators: member[g][k] is annotator k's object in group g, or −1 (k indexes
    the image's annotators in order). Annotators in turn, each matched to the groups so far on their mean boxes. */
struct ObjectGroups {
  std::vector<std::vector<int>> member;
  std::vector<std::vector<int>> groupOf;  // [k][object] -> group
  Box meanBox(size_t g, const std::vector<const SceneGraph*>& images) const;
  size_t members(size_t g) const;
};
ObjectGroups groupObjects(const std::vector<const SceneGraph*>& images, double iou, bool classAware);

/** mergeAnnotations on annotations already joined. */
Result<MergeResult> mergeJoined(const JointAnnotations& j, const PredicateAxioms& axioms, MergePolicy policy, const AgreementOptions& options);

/** Annotator k's triplets on the groups. */
Statements groupStatements(const ObjectGroups& groups, size_t k, const SceneGraph& image);

}  // namespace ogsgg
