// OpenPSG psg.json: whatever parses must write, and what it writes must read back with the same classes,
// predicates, objects' classes and triplets (a box's x2 - x1 may round, so boxes are compared to 1e-6 of their size).
#include <cmath>

#include "core/scene/formats/psg_json.h"

namespace {
bool close(double a, double b) { return std::abs(a - b) <= 1e-6 * (1 + std::abs(a) + std::abs(b)); }
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto ds = ogsgg::parsePsgJson(text, "fuzz.json");
  if (!ds) return 0;
  auto back = ogsgg::parsePsgJson(ogsgg::psgJsonText(*ds), "written.json");
  if (!back || back->images.size() != ds->images.size() || !(back->classes == ds->classes) || !(back->predicates == ds->predicates)) __builtin_trap();
  for (size_t i = 0; i < ds->images.size(); ++i) {
    const ogsgg::SceneGraph &a = ds->images[i], &b = back->images[i];
    if (a.id != b.id || a.triplets != b.triplets || a.objects.size() != b.objects.size()) __builtin_trap();
    for (size_t k = 0; k < a.objects.size(); ++k)
      if (a.objects[k].cls != b.objects[k].cls || !close(a.objects[k].box.x, b.objects[k].box.x) || !close(a.objects[k].box.w, b.objects[k].box.w) ||
          !close(a.objects[k].box.h, b.objects[k].box.h))
        __builtin_trap();
  }
  return 0;
}
