// VG-SGG: the input is VG-SGG.h5 (through a file: HDF5 reads files), with fixed small dicts and image data.
#include "core/scene/formats/vgsgg_h5.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const bool once = [] {
    ogsgg::fuzz::fileWith(R"({"idx_to_label": {"1": "person", "2": "chair"}, "idx_to_predicate": {"1": "on"}})", "VG-SGG-dicts.json");
    ogsgg::fuzz::fileWith(R"([{"image_id": 1, "width": 640, "height": 480, "url": ""}, {"image_id": 2, "width": 640, "height": 480, "url": ""}])",
                          "image_data.json");
    return true;
  }();
  (void)once;
  const std::string h5 = ogsgg::fuzz::fileWith(std::string_view(reinterpret_cast<const char*>(data), size), "VG-SGG.h5");
  (void)ogsgg::readVgSgg(h5, {});
  return 0;
}
