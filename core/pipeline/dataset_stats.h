#pragma once
// The rows of the paper's Tables 2 and 4 (DESIGN.md "Dataset conversion"), plus per-predicate counts.

#include <string>
#include <vector>

#include "core/scene/dataset.h"

namespace ogsgg {

struct DatasetStats {
  size_t images = 0;
  double connectedObjectsPerImage = 0;  // objects that take part in any triplet
  double tripletsPerImage = 0;
  double annotatedPairsPerImage = 0;    // ordered pairs with at least one triplet
  double percentPairsAnnotated = 0;     // Σ annotated pairs / Σ connected·(connected−1) × 100
  size_t triplets = 0;
  std::vector<size_t> tripletsPerPredicate;
  std::vector<size_t> imagesPerPredicate;
};

DatasetStats computeStats(const Dataset& dataset);

/** The paper's layout: one column per named dataset, rows as Table 2. */
std::string statsTable(const std::vector<std::pair<std::string, DatasetStats>>& columns);
/** Per predicate: triplets and images, one column per dataset. */
std::string predicateTable(const Vocabulary& predicates, const std::vector<std::pair<std::string, DatasetStats>>& columns);

}  // namespace ogsgg
