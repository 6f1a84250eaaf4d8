#pragma once
// A model's scores for every image of a dataset (predicate detection on the annotated boxes).

#include <string>

#include "core/scores/score_table.h"
#include "core/model/scene_graph_model.h"
#include "core/scene/dataset.h"

namespace ogsgg {

struct PredictOptions {
  RunOptions run;
  std::string imagesDir;                      // VRD-RANS: <dir>/<image id>.png (or .jpg, …)
  const FeatureBackbone* backbone = nullptr;  // VRD-RANS: default, the one the weights' header names
};

/** Columns follow the model's predicates (ScoreSet::predicates names them). Images run in parallel; a progress
 *  callback that returns false stops the work, and the result is then a cancelled error ("prediction cancelled"). */
Result<ScoreSet> predictDataset(const SceneGraphModel& model, const Dataset& dataset, const SemanticVectors& vectors,
                                const PredictOptions& options = {});

}  // namespace ogsgg
