// Scene-Graph-Benchmark's custom_prediction.json, then (after a "\n----\n" line) its custom_data_info.json; without
// one, a fixed info. What parses must give one table an image of two or more boxes, of the right shape.
#include "core/scores/sgb_predictions.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto [predictions, info] = ogsgg::fuzz::splitTwo(std::string_view(reinterpret_cast<const char*>(data), size));
  const std::string fixedInfo = R"({"idx_to_files": ["a.jpg", "b.jpg"], "ind_to_classes": ["__background__", "person", "chair"],
                                   "ind_to_predicates": ["__background__", "on", "sitting on"]})";
  std::string p(predictions), i(info.empty() ? fixedInfo : std::string(info));
  const ogsgg::Vocabulary columns({"sitting on", "on", "near"});
  auto read = ogsgg::parseSgbPredictions(p, i, "custom_prediction.json", "custom_data_info.json", columns);
  if (!read) return 0;
  for (const ogsgg::SceneGraph& g : read->detections.images) {
    if (g.objects.size() < 2) continue;
    auto t = read->scores.images.find(g.id);
    if (t == read->scores.images.end() || t->second.objects() != static_cast<int>(g.objects.size()) || t->second.predicates() != 3) __builtin_trap();
  }
  return 0;
}
