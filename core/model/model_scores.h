#pragma once
// A model's scores for every image of a dataset (predicate detection on the annotated boxes).

#include "core/eval/score_table.h"
#include "core/model/scene_graph_model.h"
#include "core/scene/dataset.h"

namespace ogsgg {

/** Columns follow the model's predicates (ScoreSet::predicates names them). Images run in parallel. */
Result<ScoreSet> predictDataset(const SceneGraphModel& model, const Dataset& dataset, const SemanticVectors& vectors, const RunOptions& run = {});

}  // namespace ogsgg
