#pragma once
// Agreement between annotators of the same images (DESIGN.md "Curation"), and their annotations merged into one.
//
// Boxes: per image and pair of annotators, maximum-weight bipartite matching on IoU (≥ 0.5 by default; class-aware
// or not): box F1 = 2·matched / (|A| + |B|), mean IoU of the matched, class agreement on the boxes matched without
// regard to class (Cohen's κ for two annotators; for more, Fleiss' κ over the objects every annotator of an image
// drew). Triplets: over the matched boxes, F1 per pair (A's triplets the other states, B's likewise), literal and
// implied-aware (a triplet the other's triplets imply by an inverse, symmetric or sub-property axiom counts as
// agreed). Krippendorff's α over candidate triplets: per image the annotators' objects are grouped (annotators in
// turn, each matched to the groups so far on the groups' mean boxes; an unmatched box starts a group); a unit is a
// candidate triplet (image, subject group, object group, predicate): one C allows for the groups' classes, or one
// somebody states. An annotator who drew both boxes judges it: 1 when they state it, 0 when not; the others give no
// value. Three α: literal; implied-aware (an annotator states what their triplets imply); graded (values are
// predicates: the unit's own when stated, else the annotator's sub- or super-property of it for the pair, else none;
// distance 0 same, ½ sub-/super-property, 1 otherwise).
// Per image, per predicate and per annotator, with each annotator rated against the majority merge of all.

#include <string>
#include <vector>

#include "core/ontology/ontology.h"
#include "core/scene/formats/label_studio.h"
#include "core/util/parallel.h"

namespace ogsgg {

struct AgreementOptions {
  double iou = 0.5;
  bool classAware = false;  // match only boxes of the same class
  Semantics semantics = Semantics::Restrictions;
  RunOptions run;
};

struct PairAgreement {
  int a = 0, b = 0;      // annotator indices
  size_t images = 0;     // annotated by both
  size_t boxesA = 0, boxesB = 0, matched = 0;
  double boxF1 = 1, meanIou = 0, classKappa = 1;
  size_t tripletsA = 0, tripletsB = 0;
  size_t agreedA = 0, agreedB = 0;                // literal: A's triplets B states, and the other way
  size_t impliedAgreedA = 0, impliedAgreedB = 0;  // A's triplets B's imply, and the other way
  double tripletF1 = 1, impliedTripletF1 = 1;
};

struct ImageAgreement {
  std::string image;
  int annotators = 0;
  double boxF1 = 1, tripletF1 = 1;  // means over the pairs of its annotators (triplets implied-aware)
  double score = 1;                 // the mean of the two: what the studio sorts by
  size_t differences = 0;           // box groups and triplet units the annotators do not all share
};

struct PredicateAgreement {
  std::string predicate;
  size_t units = 0;     // candidate units of this predicate
  double alpha = 1;     // implied-aware α over them
  std::vector<size_t> stated;  // per annotator: literal triplets of this predicate
};

struct AnnotatorRating {
  std::string annotator;
  size_t images = 0, boxes = 0, triplets = 0;
  double boxF1 = 1, tripletF1 = 1;  // against the majority merge, over their images (triplets implied-aware)
};

struct AgreementReport {
  std::vector<std::string> annotators;
  size_t images = 0;   // annotated by at least two
  size_t single = 0;   // by one only (not comparable; counted, left out)
  double iou = 0.5;
  bool classAware = false;
  std::vector<PairAgreement> pairs;
  double classKappa = 1;            // Cohen's (two annotators) or Fleiss' (more)
  std::string classKappaName;       // "Cohen" or "Fleiss"
  size_t classKappaItems = 0;
  double alpha = 1, impliedAlpha = 1, gradedAlpha = 1;
  size_t units = 0;  // candidate units judged by at least two annotators
  std::vector<ImageAgreement> perImage;  // in the order images first appear
  std::vector<PredicateAgreement> perPredicate;
  std::vector<AnnotatorRating> perAnnotator;
};

enum class MergePolicy { Majority, Union, Intersection };
const char* mergePolicyName(MergePolicy p);
Result<MergePolicy> parseMergePolicy(const std::string& name);

struct MergeConflict {
  std::string image;
  std::string what;      // "box", "class", "triplet"
  std::string subject;   // the merged box it is about ("chair 2"), or the first annotator's when dropped
  std::string object;    // triplet: its object
  std::string predicate; // triplet
  std::vector<std::string> said;  // per annotator: what they said ("chair", "—" for nothing, "stated", "not stated")
  std::string decision;  // "kept", "dropped", "class chair"
};

struct MergeResult {
  Dataset merged;  // the images in the order they first appear; vocabularies: every annotator's names
  std::vector<MergeConflict> conflicts;
};

/** Needs at least two annotators; their vocabularies are joined by name. */
Result<AgreementReport> measureAgreement(const std::vector<AnnotatorDataset>& annotators, const Ontology& ontology, const AgreementOptions& options = {});
Result<MergeResult> mergeAnnotations(const std::vector<AnnotatorDataset>& annotators, const Ontology& ontology, MergePolicy policy,
                                     const AgreementOptions& options = {});

}  // namespace ogsgg
