#pragma once
// A whole dataset evaluated the way the studio's "Evaluate dataset" shows it and `ogsgg evaluate`
// computes it by default: a model's scores on every image (predictDataset) or a score file's, then
// post levels none / constraints / axioms, K = 20 / 50 / 100, k = 1 and k = P.

#include <string>

#include "core/eval/evaluation.h"
#include "core/inspect/loaded_model.h"
#include "core/ontology/ontology.h"
#include "core/scene/dataset.h"
#include "core/scores/score_table.h"
#include "core/util/parallel.h"

namespace ogsgg {

/** run.progress sees (done, total) of each phase (the images predicted, then chunks evaluated); returning false
 *  cancels, with a cancelled error. */
Result<EvaluationReport> evaluateModelOn(const Dataset& test, const Ontology& ontology, const LoadedModel& model, const std::string& imagesDir,
                                         const std::string& variant, const RunOptions& run = {}, Semantics semantics = Semantics::Restrictions);
/** Scores whose named columns are aligned to the test set's predicates; an image the file lacks is an error naming it. */
Result<EvaluationReport> evaluateScoresOn(const Dataset& test, const Ontology& ontology, ScoreSet scores, const std::string& scoresFile,
                                          const std::string& variant, const RunOptions& run = {}, Semantics semantics = Semantics::Restrictions);

}  // namespace ogsgg
