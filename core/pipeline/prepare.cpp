#include "core/pipeline/prepare.h"

#include <sstream>

namespace ogsgg {

Status PrepareOptions::check() const {
  if (!(validationRatio >= 0 && validationRatio < 1)) return makeError("validationRatio must be in [0, 1), got " + std::to_string(validationRatio));
  return okStatus();
}

PrepareResult prepareDataset(const Dataset& source, const Ontology& ontology, const PredicateMap& map, const ClassBinding* classes,
                             const PrepareOptions& options) {
  PrepareResult r;
  r.base = computeStats(source);
  const Dataset images = options.filter.empty() ? source : filterImages(source, options.filter, &r.imageFilter);
  MappingOptions mapping = options.mapping;
  mapping.semantics = options.semantics;
  r.filtered = mapPredicates(images, map, &ontology, classes, mapping, options.run, &r.mapping);
  r.afterFilter = computeStats(r.filtered);
  if (options.augment) {
    Reasoner reasoner(ontology, SceneBinding::bind(ontology, r.filtered.classes, r.filtered.predicates), options.semantics);
    r.augmented = augmentDataset(reasoner, r.filtered, options.run, &r.augmentation);
  } else {
    r.augmented = r.filtered;
  }
  r.afterAugment = computeStats(r.augmented);
  r.split = stratifiedSplit(r.augmented, options.validationRatio, options.seed);
  r.train = computeStats(r.split.first);
  r.validation = computeStats(r.split.second);
  return r;
}

std::string prepareReport(const PrepareResult& r, const Dataset& source, const std::string& name) {
  std::ostringstream out;
  out << "# Dataset preparation: " << name << "\n\n";
  out << "OG-SGG §3.2: predicate map, filter, augmentation by the ontology's axioms, stratified split.\n\n";
  out << "```\n" << statsTable({{"Base", r.base}, {"Filter", r.afterFilter}, {"F.+Aug.", r.afterAugment}, {"train", r.train}, {"val", r.validation}})
      << "```\n\n";
  out << "Images: " << r.base.images << " in, " << r.imageFilter.droppedByTag << " dropped by tag, " << r.imageFilter.droppedByClasses
      << " by classes, " << r.mapping.droppedNoTriplets << " left without triplets, " << r.afterFilter.images << " kept.\n";
  out << "Triplets: " << r.mapping.tripletsIn << " in, " << r.mapping.tripletsOut << " after mapping; " << r.mapping.ambiguousResolvedByClasses
      << " ambiguous ones resolved by domain/range, " << r.mapping.ambiguousByPolicy << " by the --ambiguous policy, "
      << r.mapping.droppedByConstraints << " dropped by constraints; " << r.augmentation.added << " added by augmentation";
  if (!r.augmentation.byRule.empty()) {
    out << " (";
    bool first = true;
    for (const auto& [rule, n] : r.augmentation.byRule) {
      out << (first ? "" : ", ") << rule << " " << n;
      first = false;
    }
    out << ")";
  }
  out << ".\nSplit: " << r.split.buckets.size() << " buckets, " << r.split.repairs << " repair moves.\n\n";
  out << "## Source predicates\n\n| source predicate | kept | dropped |\n|---|---:|---:|\n";
  for (int p = 0; p < source.predicates.size(); ++p) {
    const size_t kept = static_cast<size_t>(p) < r.mapping.keptBySource.size() ? r.mapping.keptBySource[static_cast<size_t>(p)] : 0;
    const size_t dropped = static_cast<size_t>(p) < r.mapping.droppedBySource.size() ? r.mapping.droppedBySource[static_cast<size_t>(p)] : 0;
    if (kept + dropped) out << "| " << source.predicates.name(p) << " | " << kept << " | " << dropped << " |\n";
  }
  out << "\n## Ontology predicates\n\n```\n"
      << predicateTable(r.augmented.predicates, {{"Filter", r.afterFilter}, {"F.+Aug.", r.afterAugment}, {"train", r.train}, {"val", r.validation}})
      << "```\n";
  return out.str();
}

}  // namespace ogsgg
