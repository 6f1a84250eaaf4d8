// Noise manifests (`ogsgg synth --noise-manifest`, read by `ogsgg review --manifest`): whatever parses against the
// dataset must write and read back the same.
#include "core/curate/annotation_noise.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const ogsgg::Dataset ds = [] {
    ogsgg::Dataset d;
    d.classes = ogsgg::Vocabulary({"person", "chair"});
    d.predicates = ogsgg::Vocabulary({"next to", "behind", "sitting on"});
    for (const char* id : {"1", "2"}) d.images.push_back({id, 100, 100, {{0, {0, 0, 9, 9}, {}}, {1, {20, 0, 9, 9}, {}}, {1, {40, 0, 9, 9}, {}}}, {}, {}});
    return d;
  }();
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto m = ogsgg::parseManifest(text, "fuzz.json", ds);
  if (!m) return 0;
  const std::string written = ogsgg::manifestJson(*m, ds);
  auto back = ogsgg::parseManifest(written, "written.json", ds);
  if (!back || ogsgg::manifestJson(*back, ds) != written) __builtin_trap();
  return 0;
}
