// A detector's class names file and class map, and the YOLO decoders on outputs of any shape and value:
// the first byte picks the part, the rest is its input. What decoding returns must hold up: boxes inside
// the image and not empty, confidences in [0, 1], most confident first, labels among the classes.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>

#include "core/detect/detector_labels.h"
#include "core/detect/yolo_decoder.h"

namespace {

void check(bool ok) {
  if (!ok) std::abort();
}

void decode(const uint8_t* data, size_t size) {
  if (size < 6) return;
  const int classes = 1 + data[0] % 8, layout = data[1] % 3, n = 1 + data[2] % 32, imageW = 1 + data[3] * 4, imageH = 1 + data[4] * 4;
  data += 5;
  size -= 5;
  std::vector<cv::Mat> outs;
  if (layout == 0) {  // Darknet: one or two 2-D outputs
    outs.push_back(cv::Mat(n, 5 + classes, CV_32F, cv::Scalar(0)));
  } else {
    const int dims[] = {1, layout == 1 ? n : 4 + classes, layout == 1 ? 5 + classes : n};
    outs.push_back(cv::Mat(3, dims, CV_32F, cv::Scalar(0)));
  }
  float* p = outs[0].ptr<float>();
  const size_t count = std::min(outs[0].total(), size / 4);
  std::memcpy(p, data, count * 4);  // any bits: NaN, infinities, huge values included
  const ogsgg::Letterbox lb = ogsgg::Letterbox::fit(imageW, imageH, 64, 64);
  ogsgg::DecodeOptions o;
  o.confidence = 0.0f;
  auto found = ogsgg::decodeYolo(outs, classes, lb, imageW, imageH, o);
  if (!found) return;
  for (size_t i = 0; i < found->size(); ++i) {
    const ogsgg::Detection& d = (*found)[i];
    check(d.label >= 0 && d.label < classes);
    check(d.confidence >= 0 && d.confidence <= 1);
    check(d.box.x >= 0 && d.box.y >= 0 && d.box.w >= 1 && d.box.h >= 1 && d.box.x + d.box.w <= imageW + 1e-6 && d.box.y + d.box.h <= imageH + 1e-6);
    if (i) check((*found)[i - 1].confidence >= d.confidence);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string text(reinterpret_cast<const char*>(data + 1), size - 1);
  switch (data[0] % 3) {
    case 0: (void)ogsgg::parseClassNames(text, "fuzz.names"); break;
    case 1: {  // names, then a class map, separated by the first NUL
      const size_t cut = text.find('\0');
      auto names = ogsgg::parseClassNames(text.substr(0, cut), "fuzz.names");
      auto map = ogsgg::parseNameMap(cut == std::string::npos ? "" : text.substr(cut + 1), "fuzz.toml", "teresa", "class_map");
      if (names && map) {
        auto labels = ogsgg::DetectorLabels::fromMap(*map, *names);
        if (labels) {
          check(labels->classOf.size() == names->size());
          for (int c : labels->classOf) check(c >= -1 && c < labels->classes.size());
        }
      }
      break;
    }
    default: decode(data + 1, size - 1);
  }
  return 0;
}
