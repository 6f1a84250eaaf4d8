#pragma once
// A model's own output (Scene-Graph-Benchmark's custom_prediction.json, core/scores/sgb_predictions.h) read for a
// test set, with the model's names matched as dataset names are: its predicates by name or through a predicate map
// (a column is the mean of its sources' scores), its classes by name or through a class map (renamed to the
// ontology's labels). What `ogsgg evaluate / inspect --predictions` and the studio's File → Import Predictions read.

#include <string>
#include <vector>

#include "core/ontology/ontology.h"
#include "core/scores/sgb_predictions.h"

namespace ogsgg {

struct ModelPredictionsSource {
  std::string predictions;           // custom_prediction.json
  std::string info;                  // custom_data_info.json ("": beside the predictions)
  std::string predicateMap;          // TOML with [<mapName>.predicate_map] ("": by name)
  std::string classMap;              // TOML with [<mapName>.class_map] ("": by name)
  std::string mapName = "teresa";
};

/** `notes`: the maps' warnings, and the model's predicates no test predicate takes (never ranked). */
Result<PredictionsWithBoxes> readModelPredictions(const ModelPredictionsSource& source, const Ontology& ontology, const Vocabulary& testPredicates,
                                                  std::vector<std::string>* notes = nullptr);

}  // namespace ogsgg
