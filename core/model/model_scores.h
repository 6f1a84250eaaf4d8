#pragma once
// A model's scores for every image of a dataset (predicate detection on the annotated boxes).

#include <string>

#include "core/scores/score_table.h"
#include "core/model/scene_graph_model.h"
#include "core/scene/dataset.h"

namespace ogsgg {

/** The most objects an image may have by default: its n·(n − 1) ordered pairs are all scored (500 objects are
 *  249,500 pairs, about 2.5 s for the embedded model on this machine's two cores, and a 8 MB score table). */
inline constexpr int kDefaultMaxObjects = 500;

struct PredictOptions {
  RunOptions run;  // progress counts object pairs, so one large image moves the bar too
  std::string imagesDir;                      // VRD-RANS: <dir>/<image id>.png (or .jpg, …)
  const FeatureBackbone* backbone = nullptr;  // VRD-RANS: default, the one the weights' header names
  /** An image with more objects is an error naming it and its pair count, before any work; 0: no limit. */
  int maxObjects = kDefaultMaxObjects;
};

/** Columns follow the model's predicates (ScoreSet::predicates names them). Images run in parallel, and a large
 *  image (more pairs than an even share of the work) on every thread by itself; a progress callback that returns
 *  false stops the work, and the result is then a cancelled error ("prediction cancelled"). */
Result<ScoreSet> predictDataset(const SceneGraphModel& model, const Dataset& dataset, const SemanticVectors& vectors,
                                const PredictOptions& options = {});

}  // namespace ogsgg
