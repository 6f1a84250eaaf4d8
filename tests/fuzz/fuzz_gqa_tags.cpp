// GQA scene tags (JSON).
#include "core/scene/formats/gqa_tags.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)ogsgg::readGqaTags(ogsgg::fuzz::fileWith(std::string_view(reinterpret_cast<const char*>(data), size), "tags.json"));
  return 0;
}
