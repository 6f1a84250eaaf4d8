#pragma once
// Two annotations of one image side by side, as a lead settles them (the studio's Compare With…): boxes matched by
// maximum-weight bipartite matching on IoU (agreement.h), and what differs — a box only one drew, a class they gave
// differently, triplets only one states (implied-aware: a triplet the other's imply by an inverse, symmetric or
// sub-property axiom is no difference), and a pair of objects for which both state something the other does not (the
// predicates differ). Each difference is settled by taking mine, theirs, both or neither, applied to mine.

#include <memory>
#include <string>
#include <vector>

#include "core/curate/box_matching.h"
#include "core/ontology/ontology.h"
#include "core/scene/dataset.h"

namespace ogsgg {

class PredicateAxioms;

struct ImageDifference {
  enum class Kind { BoxOnlyMine, BoxOnlyTheirs, ClassDiffers, TripletsOnlyMine, TripletsOnlyTheirs, PredicatesDiffer };
  Kind kind = Kind::BoxOnlyMine;
  int mine = -1, theirs = -1;        // boxes: my object, their object (−1: none)
  int s = -1, o = -1;                // triplets: the pair, my objects
  std::vector<Triplet> myTriplets;   // triplets: mine the other does not imply (my objects, my predicates)
  std::vector<Triplet> theirTriplets;// theirs I do not imply (their objects, their predicates)
  std::vector<Triplet> theirsOnMine;  // the same on my objects (the predicate still theirs)
  std::string key;   // what it is about, by their indices and names: the same after any edit of mine (a settled one stays settled)
  std::string text;  // one line for people
};
const char* differenceKindName(ImageDifference::Kind k);

enum class SettleChoice { Mine, Theirs, Both, Neither };

struct AnnotationComparison {
  std::vector<BoxMatch> matches;
  std::vector<ImageDifference> differences;
  double boxF1 = 1, tripletF1 = 1;  // triplets implied-aware
  double score() const { return (boxF1 + tripletF1) / 2; }
};

/** Compares with the ontology's axioms over names (the two sides' vocabularies may differ). */
class AnnotationComparer {
 public:
  AnnotationComparer(const Ontology& ontology, Semantics semantics = Semantics::Restrictions, double iou = 0.5);
  AnnotationComparison compare(const SceneGraph& mine, const Vocabulary& myClasses, const Vocabulary& myPredicates, const SceneGraph& theirs,
                          const Vocabulary& theirClasses, const Vocabulary& theirPredicates) const;

 private:
  const Ontology& m_ontology;
  Semantics m_semantics;
  double m_iou;
  // The axioms over the last joint vocabularies (a dataset compares image after image on the same ones). Not for
  // use from several threads at once.
  mutable Vocabulary m_classes, m_predicates;
  mutable std::shared_ptr<const PredicateAxioms> m_axioms;
};

/** `mine` with the difference settled: Mine keeps it as it is; Theirs takes their side (adds their box or triplets,
    takes their class, drops mine); Both keeps mine and adds theirs; Neither drops both. A name of theirs my
    vocabularies lack is added to them. Deleting one of my boxes deletes its triplets. */
SceneGraph settleDifference(const SceneGraph& mine, Vocabulary& myClasses, Vocabulary& myPredicates, const SceneGraph& theirs,
                            const Vocabulary& theirClasses, const Vocabulary& theirPredicates, const ImageDifference& d, SettleChoice choice);

}  // namespace ogsgg
