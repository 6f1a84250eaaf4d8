#pragma once
// The reasoner applied to every image of a dataset: what `ogsgg ontology check` and `closure` run.

#include <map>
#include <string>
#include <vector>

#include "core/ontology/reasoner.h"
#include "core/scene/dataset.h"

namespace ogsgg {

struct ImageViolations {
  std::string imageId;
  std::vector<Violation> violations;
};

std::vector<ImageViolations> checkDataset(const Reasoner& reasoner, const Dataset& dataset);
/** One line per violation, "image <id>: <kind>: <explanation>", then a summary line. */
std::string violationsText(const std::vector<ImageViolations>& found, const SceneBinding& binding);

struct ClosureStats {
  size_t asserted = 0;
  size_t implied = 0;
  std::map<std::string, size_t> byRule;  // implicationRuleName -> implied triplets
};
/** The dataset with each image replaced by its closure; `explain` gets one line per implied triplet,
 *  "image <id>: <s> <p> <o>: <rule>, from <s> <p> <o>". */
Dataset closeDataset(const Reasoner& reasoner, const Dataset& dataset, const ClosureOptions& options, ClosureStats* stats = nullptr,
                     std::string* explain = nullptr);

}  // namespace ogsgg
