// Predicate and class maps (TOML tables [<name>.predicate_map] / [<name>.class_map]).
#include "core/pipeline/predicate_map.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  (void)ogsgg::parseNameMap(text, "fuzz.toml", "teresa", "predicate_map");
  (void)ogsgg::parseNameMap(text, "fuzz.toml", "teresa", "class_map");
  return 0;
}
