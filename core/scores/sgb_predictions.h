#pragma once
// Scene-Graph-Benchmark's predictions with their own boxes (DESIGN.md "The field's formats today"; what its custom
// inference writes): custom_prediction.json, per image index {bbox [[x1, y1, x2, y2]], bbox_labels, bbox_scores,
// rel_pairs [[s, o]], rel_labels, rel_scores, rel_all_scores [[background, p1, ...]]}, and custom_data_info.json
// {idx_to_files, ind_to_classes, ind_to_predicates}. Read as a detector's boxes (a Dataset, each box with its score)
// and a score table per image over a test set's predicates: a listed pair's row holds its rel_all_scores without
// the background column (columns matched by predicate name), an unlisted pair's row NaN (never ranked).

#include <string>

#include "core/scene/dataset.h"
#include "core/scores/score_table.h"
#include "core/util/result.h"

namespace ogsgg {

struct PredictionsWithBoxes {
  Dataset detections;  // classes: ind_to_classes; image ids: idx_to_files' file names without extension
  ScoreSet scores;     // columns: the test set's predicates
  std::vector<std::string> unmatchedPredicates;  // ind_to_predicates (background aside) no test predicate has
};

/** "custom_data_info.json" beside the predictions file. */
std::string predictionInfoPathFor(const std::string& predictionsPath);
/** The model's predicates (ind_to_predicates without the background), for a predicate map. */
Result<std::vector<std::string>> readSgbPredicateNames(const std::string& infoPath);
/** `testPredicates`: the score columns, each matched to ind_to_predicates by name (a predicate the model lacks is NaN);
 *  or, with `sourcesOf` (per test predicate, indices into readSgbPredicateNames' list: a predicate map's), each column
 *  the mean of its sources' finite scores (DESIGN.md "Adapting a model trained on source predicates"). */
Result<PredictionsWithBoxes> readSgbPredictions(const std::string& predictionsPath, const std::string& infoPath, const Vocabulary& testPredicates,
                                                const std::vector<std::vector<int>>* sourcesOf = nullptr);
Result<PredictionsWithBoxes> parseSgbPredictions(const std::string& predictions, const std::string& info, const std::string& predictionsName,
                                                 const std::string& infoName, const Vocabulary& testPredicates,
                                                 const std::vector<std::vector<int>>* sourcesOf = nullptr);

}  // namespace ogsgg
