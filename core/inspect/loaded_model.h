#pragma once
// A scene graph model loaded for inspection (weights, the vectors its classes go through, the image
// backbone for VRD-RANS), and its scores for one image's annotated boxes (predicate detection, as the
// paper), with columns put in the dataset's predicate order.

#include <memory>
#include <string>

#include "core/model/feature_backbone.h"
#include "core/model/scene_graph_model.h"
#include "core/model/semantic_vectors.h"
#include "core/scene/dataset.h"
#include "core/scores/score_table.h"

namespace ogsgg {

/** Shared by a UI and its worker threads: nothing in it changes after load. */
struct LoadedModel {
  std::string path;
  std::unique_ptr<SceneGraphModel> model;
  std::unique_ptr<SemanticVectors> vectors;
  std::unique_ptr<FeatureBackbone> backbone;  // VRD-RANS only
  static Result<std::shared_ptr<const LoadedModel>> load(const std::string& weights, const std::string& vectors);
};

/** Scores of every ordered pair of the image's objects, columns = the dataset's predicates (NaN where the model has none). */
Result<ScoreTable> predictImage(const LoadedModel& model, const Dataset& dataset, const SceneGraph& image, const std::string& imageFile);

}  // namespace ogsgg
