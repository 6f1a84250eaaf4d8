// og-sgg JSON: the dataset, then (after a "\n----\n" line) its names file; without one, fixed names.
#include "core/scene/formats/ogsgg_json.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto [dataset, names] = ogsgg::fuzz::splitTwo(std::string_view(reinterpret_cast<const char*>(data), size));
  const std::string fixedNames = R"({"objs": ["person", "chair", "table"], "attrs": [], "rels": ["on", "sitting on"]})";
  auto ds = ogsgg::parseOgsggJson(std::string(dataset), names.empty() ? fixedNames : std::string(names), "fuzz.json", "fuzz-names.json");
  if (ds) (void)ogsgg::writeOgsggJsonImages(*ds);  // what was read must also write
  return 0;
}
