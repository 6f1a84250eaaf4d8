// An ONNX model as our check walks it before OpenCV does (core/detect/onnx_check): any bytes, no crash, no
// read past the input, no hang.
#include <string_view>

#include "core/detect/onnx_check.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  (void)ogsgg::checkOnnxModel("fuzz.onnx", std::string_view(reinterpret_cast<const char*>(data), size));
  return 0;
}
