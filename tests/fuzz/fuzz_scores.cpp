// Score files: a zip of <image id>.npy when the input starts like a zip, else score JSON.
#include "core/scores/score_table.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view in(reinterpret_cast<const char*>(data), size);
  (void)ogsgg::readScores(ogsgg::fuzz::fileWith(in, in.starts_with("PK") ? "scores.zip" : "scores.json"));
  return 0;
}
