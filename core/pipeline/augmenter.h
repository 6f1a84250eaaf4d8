#pragma once
// OG-SGG §3.2 augmentation: every image replaced by its closure under the ontology's symmetric,
// inverse, transitive and subproperty rules. Asserted triplets are all kept; no self-loop is emitted.

#include <map>
#include <string>
#include <vector>

#include "core/ontology/reasoner.h"
#include "core/scene/dataset.h"
#include "core/util/parallel.h"

namespace ogsgg {

struct AugmentReport {
  size_t images = 0, asserted = 0, added = 0;
  std::map<std::string, size_t> byRule;  // "symmetric", "inverse", "transitive", "subproperty"
  std::vector<size_t> byPredicate;       // added triplets per predicate of the dataset
};

Dataset augmentDataset(const Reasoner& reasoner, const Dataset& dataset, const RunOptions& run = {}, AugmentReport* report = nullptr);

}  // namespace ogsgg
