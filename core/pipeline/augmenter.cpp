#include "core/pipeline/augmenter.h"

namespace ogsgg {
Dataset augmentDataset(const Reasoner& reasoner, const Dataset& dataset, const RunOptions& run, AugmentReport* report) {
  Dataset out;
  out.classes = dataset.classes;
  out.predicates = dataset.predicates;
  out.images.resize(dataset.images.size());
  std::vector<std::vector<Implication>> why(dataset.images.size());
  parallelFor(dataset.images.size(), run, [&](size_t i) { out.images[i] = reasoner.closure(dataset.images[i], {}, &why[i]); });
  if (report) {
    AugmentReport r;
    r.images = dataset.images.size();
    r.byPredicate.assign(static_cast<size_t>(dataset.predicates.size()), 0);
    for (size_t i = 0; i < dataset.images.size(); ++i) {
      r.asserted += dataset.images[i].triplets.size();
      r.added += why[i].size();
      for (const Implication& imp : why[i]) {
        ++r.byRule[implicationRuleName(imp.kind)];
        ++r.byPredicate[static_cast<size_t>(imp.triplet.p)];
      }
    }
    *report = r;
  }
  return out;
}

}  // namespace ogsgg
