// Word vectors: word2vec/GloVe/fastText text, or word2vec binary.
#include "core/model/semantic_vectors.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto v = ogsgg::SemanticVectors::load(ogsgg::fuzz::fileWith(std::string_view(reinterpret_cast<const char*>(data), size), "v.vec"));
  if (v) (void)v->lookup("person chair", true);
  return 0;
}
