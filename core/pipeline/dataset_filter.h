#pragma once
// OG-SGG §3.2 filtering: ad-hoc image filters (a tag's value, classes present or absent), then the
// predicate map: triplets whose predicate maps to nothing are dropped, images left with no
// triplets are dropped, objects stay.

#include <optional>
#include <string>
#include <vector>

#include "core/pipeline/predicate_map.h"
#include "core/scene/dataset.h"
#include "core/util/parallel.h"

namespace ogsgg {

struct ImageFilter {
  std::vector<std::pair<std::string, std::string>> tagEquals;  // keep images whose tag has this value (all must hold)
  std::vector<std::string> withClasses;                        // keep images with at least one of these classes
  std::vector<std::string> withoutClasses;                     // drop images with any of these classes
  /** Names every class the dataset does not have. */
  Status check(const Vocabulary& classes) const;
  bool empty() const { return tagEquals.empty() && withClasses.empty() && withoutClasses.empty(); }
};

enum class AmbiguousPolicy { All, First, Drop };

struct MappingOptions {
  AmbiguousPolicy ambiguous = AmbiguousPolicy::All;
  bool enforceConstraints = false;  // drop triplets whose classes are known and outside C (beyond the paper)
  Semantics semantics = Semantics::Restrictions;  // the C that enforceConstraints asks
};

struct FilterReport {
  size_t imagesIn = 0, imagesKept = 0, droppedByTag = 0, droppedByClasses = 0, droppedNoTriplets = 0;
  size_t tripletsIn = 0, tripletsOut = 0;
  std::vector<size_t> keptBySource, droppedBySource;  // per source predicate
  std::vector<size_t> byTarget;                       // triplets per output predicate
  size_t ambiguousResolvedByClasses = 0, ambiguousByPolicy = 0, droppedByConstraints = 0;
};

/** Ad-hoc filters only: the dataset keeps its vocabularies. */
Dataset filterImages(const Dataset& dataset, const ImageFilter& filter, FilterReport* report = nullptr);

/**
 * Maps predicates through `map` (classes through `classes`, which may be null: then ambiguous sources
 * follow the policy) and drops what does not map. The result's predicates are map.targets.
 */
Dataset mapPredicates(const Dataset& dataset, const PredicateMap& map, const Ontology* ontology, const ClassBinding* classes,
                      const MappingOptions& options, const RunOptions& run = {}, FilterReport* report = nullptr);

}  // namespace ogsgg
