#pragma once
// The experiment's report (OG-SGG Tables 2 and 3, issue 20): every seed's rows as CSV / JSON, the Markdown
// tables as mean ± sd over seeds, the paired-bootstrap intervals of the paper's contrasts, the gap between
// counting implied triplets towards K and letting them in free, and what the numbers say.

#include <string>
#include <vector>

#include "core/experiment/experiment.h"

namespace ogsgg {

struct ExperimentReportInput {
  const ExperimentOptions* options = nullptr;
  const std::vector<EvaluationReport>* reports = nullptr;  // one per seed, in options->seeds order
  std::string statsTable;                                  // Table 2, first seed
  std::string testName;                                    // the test set as the report names it
  size_t testImages = 0;
  double seconds = 0;
};

struct ExperimentReport {
  std::string markdown, csv, json;
};

/** The label of a row's post-processing in the experiment's tables ("axioms (implied free)" for the free row). */
std::string experimentPostLabel(const EvaluationRow& row);

Result<ExperimentReport> buildExperimentReport(const ExperimentReportInput& in);

}  // namespace ogsgg
