#pragma once
// The whole OG-SGG §3.2 recipe in one call: ad-hoc filters, predicate mapping, augmentation by the
// ontology's axioms, stratified train/validation split; with the statistics of each stage.

#include <string>

#include "core/pipeline/augmenter.h"
#include "core/pipeline/dataset_filter.h"
#include "core/pipeline/dataset_stats.h"
#include "core/pipeline/stratifier.h"

namespace ogsgg {

struct PrepareOptions {
  ImageFilter filter;
  MappingOptions mapping;
  bool augment = true;
  Semantics semantics = Semantics::Restrictions;  // the augmentation's rules (chains under restrictions) and the mapping's C
  double validationRatio = 0.1;  // the paper's split_size
  unsigned seed = 3135134162u;   // the paper's random_seed
  RunOptions run;
  Status check() const;
};

struct PrepareResult {
  Dataset filtered, augmented;
  StratifiedSplit split;
  FilterReport imageFilter, mapping;
  AugmentReport augmentation;
  DatasetStats base, afterFilter, afterAugment, train, validation;
};

PrepareResult prepareDataset(const Dataset& source, const Ontology& ontology, const PredicateMap& map, const ClassBinding* classes,
                             const PrepareOptions& options);

/** Markdown report: the Table 2 rows for Base / Filter / F.+Aug. / train / val, and per-predicate counts. */
std::string prepareReport(const PrepareResult& result, const Dataset& source, const std::string& name);

}  // namespace ogsgg
