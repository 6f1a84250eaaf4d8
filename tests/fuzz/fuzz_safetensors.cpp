// safetensors weights, then the model header they carry.
#include "core/model/safetensors.h"
#include "core/model/scene_graph_model.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  if (ogsgg::SafeTensors::parse(bytes, "fuzz.safetensors")) (void)ogsgg::SceneGraphModel::load(ogsgg::fuzz::fileWith(bytes, "m.safetensors"));
  return 0;
}
