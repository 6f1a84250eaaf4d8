#pragma once
// An ONNX model checked by us before OpenCV reads it: OpenCV's importer trusts the file, and a hostile one
// crashes it or reads past its buffers (a Conv with group=0 divides by zero; an initializer whose dims claim
// more elements than its data holds is read past the end; a dim of 2^32 + 24 wraps to 24). We walk the
// protobuf ourselves: every initializer's dims are in range and its data is exactly what they claim; Conv and
// ConvTranspose attributes (group, kernel_shape, strides, dilations, pads) are in range; nested graphs too.

#include <string>
#include <string_view>

#include "core/util/result.h"

namespace ogsgg {

/** `file` names the model in messages: "model.onnx: initializer \"W\": dims [1000] claim 1000 floats, its data holds 10". */
Status checkOnnxModel(const std::string& file, std::string_view bytes);

}  // namespace ogsgg
