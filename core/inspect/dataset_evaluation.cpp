#include "core/inspect/dataset_evaluation.h"

#include "core/model/model_scores.h"
#include "core/ontology/scene_binding.h"

namespace ogsgg {

Result<EvaluationReport> evaluateScoresOn(const Dataset& test, const Ontology& ontology, ScoreSet scores, const std::string& scoresFile,
                                          const std::string& variant, const RunOptions& run, Semantics semantics) {
  if (auto s = fitScores(scores, test, scoresFile); !s) return s.error();
  const int P = test.predicates.size();
  EvaluationOptions options;
  options.ks = {1, P};
  options.run = run;  // progress over chunks of images, per level and k
  options.semantics = semantics;
  EvaluationReport report;
  const SceneBinding binding = SceneBinding::bind(ontology, test.classes, test.predicates);
  if (auto s = evaluate(test, scores, ontology, binding, nullptr, options, variant, report); !s) return s.error();
  return report;
}

Result<EvaluationReport> evaluateModelOn(const Dataset& test, const Ontology& ontology, const LoadedModel& model, const std::string& imagesDir,
                                         const std::string& variant, const RunOptions& run, Semantics semantics) {
  auto scores = predictDataset(*model.model, test, *model.vectors, {run, imagesDir, model.backbone.get()});
  if (!scores) return scores.error();
  return evaluateScoresOn(test, ontology, std::move(scores).value(), model.path, variant, run, semantics);
}

}  // namespace ogsgg
