#pragma once
// A whole evaluation: a test dataset, a model's scores, the ontology; every post-processing level
// and graph constraint k, every K; the paper's report tables (Tables 3, 5-8) as text, Markdown, CSV, JSON.

#include <map>
#include <string>
#include <vector>

#include "core/eval/metrics.h"
#include "core/ontology/scene_binding.h"
#include "core/scene/dataset.h"
#include "core/util/parallel.h"

namespace ogsgg {

struct EvaluationOptions {
  std::vector<PostLevel> levels{PostLevel::None, PostLevel::Constraints, PostLevel::Axioms};
  std::vector<int> Ks{20, 50, 100};
  std::vector<int> ks;  // graph constraints; empty: {1, P}
  RecallDivisor divisor = RecallDivisor::MinKGt;
  ImpliedTriplets implied = ImpliedTriplets::Free;  // the axioms level's implied triplets
  Semantics semantics = Semantics::Restrictions;    // which axioms the constraints and axioms levels use
  RunOptions run;
  Status check() const;
};

struct EvaluationRow {
  std::string variant;  // e.g. the training set or model
  PostLevel level = PostLevel::None;
  std::map<int, std::map<int, MetricValues>> values;  // k -> K -> metrics
  ImpliedTriplets implied = ImpliedTriplets::Free;     // axioms rows: how implied triplets were counted
};

/** The row's post-processing as reports print it: "none", "constraints", "axioms" (implied free, the
 *  default), "axioms (implied counted)", "axioms (no implied)". */
std::string postName(const EvaluationRow& row);

struct EvaluationReport {
  std::vector<std::string> predicates;
  std::vector<int> Ks, ks;
  RecallDivisor divisor = RecallDivisor::MinKGt;
  bool zeroShot = false;  // a training set was given
  size_t imagesEvaluated = 0, imagesSkipped = 0;
  std::vector<EvaluationRow> rows;
};

/** Training triplets by class and predicate names, for zR@K. */
TrainingTriplets trainingTriplets(const Dataset& train);

/**
 * Evaluates `scores` (columns = test.predicates) on `test`. Rows for every level are appended to
 * `report` (which may already hold other variants: their settings must agree). A progress callback
 * (options.run) that returns false stops it with a cancelled error ("evaluation cancelled").
 */
Status evaluate(const Dataset& test, const ScoreSet& scores, const Ontology& ontology, const SceneBinding& binding,
                const TrainingTriplets* train, const EvaluationOptions& options, const std::string& variant, EvaluationReport& report);

enum class ReportFormat { Text, Markdown, Csv, Json };
/** By extension: .md, .csv, .json, anything else text. */
ReportFormat reportFormatFor(const std::string& path);
std::string formatReport(const EvaluationReport& report, ReportFormat format);

}  // namespace ogsgg
