// A Darknet .cfg as our check reads it before OpenCV does (core/detect/darknet_cfg): any text, no crash, no
// hang; a refusal names a line of the file.
#include <cstdlib>
#include <string>

#include "core/detect/darknet_cfg.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const ogsgg::Status st = ogsgg::checkDarknetCfg("fuzz.cfg", text);
  if (!st && st.error().line < 1) std::abort();
  return 0;
}
