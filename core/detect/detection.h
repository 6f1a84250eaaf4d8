#pragma once
// What an object detector proposes: a box in image pixels, the detector's class and its confidence.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/scene/scene_graph.h"
#include "core/util/result.h"

namespace ogsgg {

struct Detection {
  int label = -1;  // index into the detector's class names
  float confidence = 0;
  Box box;
};

/** Anything that proposes boxes for an image: OpenCV dnn networks (DnnDetector), or a test's stand-in. */
class ObjectDetector {
 public:
  virtual ~ObjectDetector() = default;
  virtual const std::vector<std::string>& classNames() const = 0;
  /** Proposals for an 8-bit BGR image, most confident first, after class-wise non-maximum suppression. */
  virtual Result<std::vector<Detection>> detect(const cv::Mat& bgr) = 0;
};

}  // namespace ogsgg
