#include "core/pipeline/dataset_stats.h"

#include <cstdio>
#include <functional>
#include <set>

namespace ogsgg {

DatasetStats computeStats(const Dataset& dataset) {
  DatasetStats s;
  s.images = dataset.images.size();
  s.tripletsPerPredicate.assign(static_cast<size_t>(dataset.predicates.size()), 0);
  s.imagesPerPredicate.assign(static_cast<size_t>(dataset.predicates.size()), 0);
  double connected = 0, pairs = 0, possible = 0;
  for (const SceneGraph& g : dataset.images) {
    std::set<int> objects, preds;
    std::set<std::pair<int, int>> annotated;
    for (const Triplet& t : g.triplets) {
      objects.insert(t.s);
      objects.insert(t.o);
      annotated.insert({t.s, t.o});
      preds.insert(t.p);
      ++s.tripletsPerPredicate[static_cast<size_t>(t.p)];
    }
    for (int p : preds) ++s.imagesPerPredicate[static_cast<size_t>(p)];
    const double c = static_cast<double>(objects.size());
    connected += c;
    pairs += static_cast<double>(annotated.size());
    possible += c * (c - 1);
    s.triplets += g.triplets.size();
  }
  if (s.images > 0) {
    const double n = static_cast<double>(s.images);
    s.connectedObjectsPerImage = connected / n;
    s.tripletsPerImage = static_cast<double>(s.triplets) / n;
    s.annotatedPairsPerImage = pairs / n;
  }
  s.percentPairsAnnotated = possible > 0 ? 100.0 * pairs / possible : 0;
  return s;
}

namespace {

std::string cell(const std::string& text, size_t width) { return std::string(width > text.size() ? width - text.size() : 0, ' ') + text; }

std::string fixed2(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", v);
  return buf;
}

}  // namespace

std::string statsTable(const std::vector<std::pair<std::string, DatasetStats>>& columns) {
  size_t width = 10;
  for (const auto& [name, s] : columns) width = std::max(width, name.size() + 2);
  const std::vector<std::pair<std::string, std::function<std::string(const DatasetStats&)>>> rows = {
      {"Number of images", [](const DatasetStats& s) { return std::to_string(s.images); }},
      {"Connected objects/image", [](const DatasetStats& s) { return fixed2(s.connectedObjectsPerImage); }},
      {"Triplets/image", [](const DatasetStats& s) { return fixed2(s.tripletsPerImage); }},
      {"Annotated pairs/image", [](const DatasetStats& s) { return fixed2(s.annotatedPairsPerImage); }},
      {"% pairs with annotations", [](const DatasetStats& s) { return fixed2(s.percentPairsAnnotated); }},
  };
  std::string out = cell("", 26);
  for (const auto& [name, s] : columns) out += cell(name, width);
  out += "\n";
  for (const auto& [label, value] : rows) {
    out += cell(label, 26);
    for (const auto& [name, s] : columns) out += cell(value(s), width);
    out += "\n";
  }
  return out;
}

std::string predicateTable(const Vocabulary& predicates, const std::vector<std::pair<std::string, DatasetStats>>& columns) {
  size_t width = 18;
  for (const auto& [name, s] : columns) width = std::max(width, name.size() + 2);
  std::string out = cell("predicate", 20);
  for (const auto& [name, s] : columns) out += cell(name + " (trip/img)", width + 12);
  out += "\n";
  for (int p = 0; p < predicates.size(); ++p) {
    out += cell(predicates.name(p), 20);
    for (const auto& [name, s] : columns) {
      const size_t t = static_cast<size_t>(p) < s.tripletsPerPredicate.size() ? s.tripletsPerPredicate[static_cast<size_t>(p)] : 0;
      const size_t i = static_cast<size_t>(p) < s.imagesPerPredicate.size() ? s.imagesPerPredicate[static_cast<size_t>(p)] : 0;
      out += cell(std::to_string(t) + " / " + std::to_string(i), width + 12);
    }
    out += "\n";
  }
  return out;
}

}  // namespace ogsgg
