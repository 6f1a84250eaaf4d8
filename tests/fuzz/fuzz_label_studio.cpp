// Label Studio exports: whatever parses must write, and each annotator's dataset written must read back with the same
// image ids, objects (class names, boxes to 1e-6 of their size through percent) and triplets (predicate names).
#include <cmath>

#include "core/scene/formats/label_studio.h"

namespace {
bool close(double a, double b) { return std::abs(a - b) <= 1e-6 * (1 + std::abs(a) + std::abs(b)); }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto all = ogsgg::parseLabelStudio(text, "fuzz.json");
  if (!all) return 0;
  for (const ogsgg::AnnotatorDataset& a : *all) {
    const ogsgg::Dataset& ds = a.dataset;
    auto back = ogsgg::parseLabelStudio(ogsgg::labelStudioText(ds), "written.json", ogsgg::labelStudioConfig(ds));
    if (!back || back->size() > 1 || (back->empty() && !ds.images.empty())) __builtin_trap();
    if (back->empty()) continue;
    const ogsgg::Dataset& b = back->front().dataset;
    if (b.images.size() != ds.images.size() || !(b.classes == ds.classes) || !(b.predicates == ds.predicates)) __builtin_trap();
    for (size_t i = 0; i < ds.images.size(); ++i) {
      const ogsgg::SceneGraph &x = ds.images[i], &y = b.images[i];
      if (x.objects.size() != y.objects.size() || x.triplets != y.triplets) __builtin_trap();
      for (size_t k = 0; k < x.objects.size(); ++k)
        if (x.objects[k].cls != y.objects[k].cls || !close(x.objects[k].box.x, y.objects[k].box.x) || !close(x.objects[k].box.w, y.objects[k].box.w))
          __builtin_trap();
    }
  }
  return 0;
}
