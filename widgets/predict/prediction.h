#pragma once
// What the predict view computes for one image (no Qt): the model's scores on the annotated boxes
// (predicate detection, as the paper), adapted to the dataset's predicates by name; then the baseline
// (no pruning) and the OG-SGG ranking at a post level, each triplet marked matched / not matched
// against the annotation, the pruned triplets with their reasons, and R@K / mR@K of both.

#include <memory>
#include <string>
#include <vector>

#include "core/eval/post_processor.h"
#include "core/scores/score_table.h"
#include "core/model/scene_graph_model.h"
#include "core/model/semantic_vectors.h"
#include "core/ontology/ontology.h"
#include "core/scene/dataset.h"

namespace ogsgg {

/** A loaded model and the vectors its classes go through; shared by the UI and its worker thread. */
struct LoadedModel {
  std::string path;
  std::unique_ptr<SceneGraphModel> model;
  std::unique_ptr<SemanticVectors> vectors;
  std::unique_ptr<FeatureBackbone> backbone;  // VRD-RANS only
  static Result<std::shared_ptr<const LoadedModel>> load(const std::string& weights, const std::string& vectors);
};

/** Scores of every ordered pair of the image's objects, columns = the dataset's predicates (NaN where the model has none). */
Result<ScoreTable> predictImage(const LoadedModel& model, const Dataset& dataset, const SceneGraph& image, const std::string& imageFile);

struct GraphTriplet {
  RankedTriplet triplet;  // p: the dataset predicate
  bool matched = false;   // in the annotation
};

struct ImageMetrics {
  double recallK1 = 0, recallKP = 0, meanRecallK1 = 0, meanRecallKP = 0;  // in %, at the chosen K
};

struct ImageComparison {
  std::vector<GraphTriplet> baseline, ogsgg;
  std::vector<PrunedTriplet> pruned;
  ImageMetrics baselineMetrics, ogsggMetrics;
};

/** Baseline vs OG-SGG for one image: top-K under graph constraint k; metrics at k = 1 and k = P. */
ImageComparison compareImage(const Ontology& ontology, const Dataset& dataset, const SceneGraph& image, const ScoreTable& scores, int K, int k,
                             PostLevel level);

/** One sentence per person of the graph ("Person 1 is sitting on chair 2. Person 1 is holding cup 1."). */
std::string captions(const Dataset& dataset, const SceneGraph& image, const std::vector<GraphTriplet>& graph);

/** The image as RDF Turtle individuals of the ontology: each object typed by its class, each triplet a property assertion. */
std::string sceneTurtle(const Ontology& ontology, const Dataset& dataset, const SceneGraph& image, const std::vector<GraphTriplet>& graph);

}  // namespace ogsgg
