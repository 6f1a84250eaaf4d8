// SGG-Benchmark's COCO with relations: whatever parses must write, and what it writes must read back equal.
#include "core/scene/formats/coco_relations.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto ds = ogsgg::parseCocoRelations(text, "fuzz.json");
  if (!ds) return 0;
  auto back = ogsgg::parseCocoRelations(ogsgg::cocoRelationsText(*ds), "written.json");
  if (!back || back->images != ds->images || !(back->classes == ds->classes) || !(back->predicates == ds->predicates)) __builtin_trap();
  return 0;
}
