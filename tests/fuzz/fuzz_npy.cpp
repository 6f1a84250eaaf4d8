// A .npy array, as score zips hold them.
#include "core/util/npy.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)ogsgg::decodeNpyFloat(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.npy");
  return 0;
}
