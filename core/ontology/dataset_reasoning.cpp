#include "core/ontology/dataset_reasoning.h"

#include <sstream>

namespace ogsgg {

std::vector<ImageViolations> checkDataset(const Reasoner& reasoner, const Dataset& dataset) {
  std::vector<ImageViolations> out;
  for (const SceneGraph& g : dataset.images) {
    auto v = reasoner.violations(g);
    if (!v.empty()) out.push_back({g.id, std::move(v)});
  }
  return out;
}

std::string violationsText(const std::vector<ImageViolations>& found, const SceneBinding& binding) {
  std::ostringstream out;
  for (const std::string& p : binding.problems) out << "vocabulary: " << p << "\n";
  size_t total = 0;
  for (const ImageViolations& img : found) {
    for (const Violation& v : img.violations) {
      out << "image " << img.imageId << ": " << violationKindName(v.kind) << ": " << v.explanation << "\n";
      ++total;
    }
  }
  out << total << " violation" << (total == 1 ? "" : "s") << " in " << found.size() << " image" << (found.size() == 1 ? "" : "s")
      << "\n";
  return out.str();
}

Dataset closeDataset(const Reasoner& reasoner, const Dataset& dataset, const ClosureOptions& options, ClosureStats* stats, std::string* explain) {
  Dataset out;
  out.classes = dataset.classes;
  out.predicates = dataset.predicates;
  out.images.reserve(dataset.images.size());
  std::vector<Implication> implied;
  for (const SceneGraph& g : dataset.images) {
    implied.clear();
    out.images.push_back(reasoner.closure(g, options, &implied));
    if (stats) {
      stats->asserted += g.triplets.size();
      stats->implied += out.images.back().triplets.size() - g.triplets.size();
      for (const Implication& i : implied) ++stats->byRule[implicationRuleName(i.kind)];
    }
    if (explain)
      for (const Implication& i : implied) {
        const std::string p = i.triplet.p >= 0 && i.triplet.p < dataset.predicates.size() ? dataset.predicates.name(i.triplet.p) : "?";
        const std::string from = i.from.property >= 0 ? reasoner.objectName(g, i.from.s) + " " + reasoner.ontology().property(i.from.property).label + " " +
                                                            reasoner.objectName(g, i.from.o)
                                                      : "";
        *explain += "image " + g.id + ": " + reasoner.objectName(g, i.triplet.s) + " " + p + " " + reasoner.objectName(g, i.triplet.o) + ": " +
                    i.rule + (from.empty() ? "" : ", from " + from) + "\n";
      }
  }
  return out;
}

}  // namespace ogsgg
