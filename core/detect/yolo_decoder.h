#pragma once
// The outputs of YOLO detectors turned into boxes in image pixels. Three head layouts, told apart by shape:
// - Darknet (OpenCV's [yolo] / [region] layers): one 2-D output per scale, rows [cx, cy, w, h, objectness,
//   class scores × objectness], coordinates as fractions of the network input;
// - YOLOv5-style ONNX: [1, N, 5 + C], rows [cx, cy, w, h, objectness, class scores], network-input pixels;
// - YOLOv8-style ONNX: [1, 4 + C, N], columns [cx, cy, w, h, class scores], network-input pixels
//   (the one shape that fits both, [1, 4 + C, 5 + C], is read as YOLOv5).
// The image goes in letterboxed (scaled to fit, centred, grey padding), so boxes are mapped back through it.

#include <vector>

#include <opencv2/core.hpp>

#include "core/detect/detection.h"

namespace ogsgg {

enum class YoloHead { Darknet, YoloV5, YoloV8 };
const char* yoloHeadName(YoloHead head);

/** How an image was fitted into the network input: net = image · scale + pad. */
struct Letterbox {
  int netWidth = 0, netHeight = 0;
  double scale = 1, padX = 0, padY = 0;
  static Letterbox fit(int imageWidth, int imageHeight, int netWidth, int netHeight);
  /** The image letterboxed into netWidth × netHeight (padding grey 114, as YOLOv5 trains with). */
  cv::Mat apply(const cv::Mat& image) const;
};

/** The layout of `outputs` for a detector of `classes` classes; an error says which shape was found. */
Result<YoloHead> yoloHeadOf(const std::vector<cv::Mat>& outputs, int classes);

struct DecodeOptions {
  float confidence = 0.25f;  // proposals below are dropped
  float nms = 0.45f;         // IoU above which a less confident box of the same class is suppressed
  int maxDetections = 300;
};

/** Boxes in image pixels (clipped to the image; empty ones dropped), class-wise NMS, most confident first. */
Result<std::vector<Detection>> decodeYolo(const std::vector<cv::Mat>& outputs, int classes, const Letterbox& letterbox, int imageWidth, int imageHeight,
                                          const DecodeOptions& options);

/** Class-wise non-maximum suppression (greedy, as OpenCV's NMSBoxes per class), stopping at maxDetections kept
 *  (0: no limit); the result sorted by confidence. Work: candidates × kept of their class. */
std::vector<Detection> suppressPerClass(std::vector<Detection> detections, float nms, int maxDetections);

}  // namespace ogsgg
