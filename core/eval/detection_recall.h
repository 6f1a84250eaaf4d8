#pragma once
// Scene graph detection (SGDet), for evaluating the whole pipeline as the SGG literature does: the model's
// triplets are ranked on a detector's boxes, not the annotated ones, and a predicted triplet matches an
// annotated one when its predicate and both classes are the same and both boxes overlap the annotated
// boxes with IoU ≥ 0.5. R@K = matched annotated triplets / annotated triplets of the image, averaged over
// the images; mR@K averages that per predicate over the images that have it, summed over predicates / P
// (absent ones add zero, as predicate detection's mR@K). OG-SGG's post-processing runs on the detected
// classes at each level, as on annotated boxes.

#include <map>
#include <string>
#include <vector>

#include "core/eval/evaluation.h"

namespace ogsgg {

double intersectionOverUnion(const Box& a, const Box& b);

/** SGDet scores every ordered pair of an image's detections, so their number is bounded: by default the 80 most
 *  confident of each image are kept, as SGDet evaluations keep a fixed number per image. */
inline constexpr int kDefaultMaxDetections = 80;

/** Keeps each image's `maxPerImage` most confident objects (by score, highest first; an object without a score
 *  counts as certain; ties keep the file's order), in their original order; triplets between kept objects are
 *  renumbered, the others dropped. Returns how many images had more. */
size_t keepMostConfident(Dataset& detections, int maxPerImage);

struct DetectionRecallOptions {
  std::vector<PostLevel> levels{PostLevel::None, PostLevel::Constraints, PostLevel::Axioms};
  std::vector<int> Ks{20, 50, 100};
  int k = 1;          // graph constraint
  double iou = 0.5;
  ImpliedTriplets implied = ImpliedTriplets::Free;
  Semantics semantics = Semantics::Restrictions;
  Status check() const;
};

struct DetectionRecallRow {
  PostLevel level = PostLevel::None;
  std::map<int, double> recall, meanRecall;  // K -> value in [0, 1]
};

struct DetectionRecallReport {
  std::vector<int> Ks;
  int k = 1;
  double iou = 0.5;
  size_t images = 0;             // annotated images with triplets
  size_t withoutDetections = 0;  // of those, the ones the detections lack or give fewer than two boxes (recall 0)
  int maxDetections = 0;         // when the detections were cut to the most confident (keepMostConfident)
  size_t trimmed = 0;            // images that had more
  std::vector<DetectionRecallRow> rows;
};

/**
 * `detections`: the detector's boxes per image (matched to `test` by id; classes matched by name), `scores`: the
 * model's scores on those boxes, columns = test.predicates. A table of the wrong shape is an error naming the image.
 */
Result<DetectionRecallReport> evaluateDetections(const Dataset& test, const Dataset& detections, const ScoreSet& scores, const Ontology& ontology,
                                                 const DetectionRecallOptions& options);

/** The table for a report: Markdown, or aligned text. */
std::string formatDetectionRecall(const DetectionRecallReport& report, ReportFormat format);

}  // namespace ogsgg
