#include "core/detect/yolo_decoder.h"

#include <algorithm>
#include <cmath>
#include <map>

#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

namespace ogsgg {
namespace {

std::string shapeText(const cv::Mat& m) {
  std::string s = "[";
  for (int d = 0; d < m.dims; ++d) s += (d ? ", " : "") + std::to_string(m.size[d]);
  return s + "]";
}

// One proposal in network-input pixels, to image pixels through the letterbox, clipped to the image.
bool place(double cx, double cy, double w, double h, const Letterbox& lb, int imageWidth, int imageHeight, Box& out) {
  if (!std::isfinite(cx) || !std::isfinite(cy) || !std::isfinite(w) || !std::isfinite(h)) return false;
  const double x1 = std::clamp((cx - w / 2 - lb.padX) / lb.scale, 0.0, static_cast<double>(imageWidth));
  const double y1 = std::clamp((cy - h / 2 - lb.padY) / lb.scale, 0.0, static_cast<double>(imageHeight));
  const double x2 = std::clamp((cx + w / 2 - lb.padX) / lb.scale, 0.0, static_cast<double>(imageWidth));
  const double y2 = std::clamp((cy + h / 2 - lb.padY) / lb.scale, 0.0, static_cast<double>(imageHeight));
  if (x2 - x1 < 1 || y2 - y1 < 1) return false;
  out = {x1, y1, x2 - x1, y2 - y1};
  return true;
}

}  // namespace

const char* yoloHeadName(YoloHead head) {
  switch (head) {
    case YoloHead::Darknet: return "darknet";
    case YoloHead::YoloV5: return "yolov5";
    case YoloHead::YoloV8: return "yolov8";
  }
  return "?";
}

Letterbox Letterbox::fit(int imageWidth, int imageHeight, int netWidth, int netHeight) {
  Letterbox lb;
  lb.netWidth = netWidth;
  lb.netHeight = netHeight;
  lb.scale = std::min(static_cast<double>(netWidth) / imageWidth, static_cast<double>(netHeight) / imageHeight);
  const int w = static_cast<int>(std::lround(imageWidth * lb.scale)), h = static_cast<int>(std::lround(imageHeight * lb.scale));
  lb.padX = (netWidth - w) / 2;
  lb.padY = (netHeight - h) / 2;
  return lb;
}

cv::Mat Letterbox::apply(const cv::Mat& image) const {
  cv::Mat out(netHeight, netWidth, image.type(), cv::Scalar::all(114));
  const int x = static_cast<int>(padX), y = static_cast<int>(padY);
  const int w = std::min(static_cast<int>(std::lround(image.cols * scale)), netWidth - x);
  const int h = std::min(static_cast<int>(std::lround(image.rows * scale)), netHeight - y);
  cv::Mat resized;
  cv::resize(image, resized, cv::Size(std::max(1, w), std::max(1, h)), 0, 0, cv::INTER_LINEAR);
  resized.copyTo(out(cv::Rect(x, y, resized.cols, resized.rows)));
  return out;
}

Result<YoloHead> yoloHeadOf(const std::vector<cv::Mat>& outputs, int classes) {
  if (outputs.empty()) return makeError("the detector has no outputs");
  const cv::Mat& first = outputs.front();
  if (first.dims == 2) {
    for (const cv::Mat& m : outputs)
      if (m.dims != 2 || m.cols != 5 + classes)
        return makeError("a Darknet output of shape " + shapeText(m) + " does not have 5 + " + std::to_string(classes) +
                         " columns (box, objectness, one per class name)");
    return YoloHead::Darknet;
  }
  if (outputs.size() == 1 && first.dims == 3 && first.size[0] == 1) {
    // [1, 4 + C, 5 + C] fits both (4 + C proposals, or 5 + C); real heads have thousands of proposals. Read as YOLOv5.
    if (first.size[2] == 5 + classes) return YoloHead::YoloV5;
    if (first.size[1] == 4 + classes) return YoloHead::YoloV8;
  }
  std::string shapes;
  for (const cv::Mat& m : outputs) shapes += (shapes.empty() ? "" : ", ") + shapeText(m);
  return makeError("the detector's output " + shapes + " is neither YOLOv5-style [1, N, " + std::to_string(5 + classes) + "] nor YOLOv8-style [1, " +
                   std::to_string(4 + classes) + ", N] for " + std::to_string(classes) + " class names, nor Darknet's");
}

Result<std::vector<Detection>> decodeYolo(const std::vector<cv::Mat>& outputs, int classes, const Letterbox& lb, int imageWidth, int imageHeight,
                                          const DecodeOptions& options) {
  auto head = yoloHeadOf(outputs, classes);
  if (!head) return head.error();
  std::vector<Detection> found;
  auto consider = [&](const float* row, size_t stride, double cx, double cy, double w, double h, double objectness, int firstClass) {
    int best = 0;
    float bestScore = row[static_cast<size_t>(firstClass) * stride];
    for (int c = 1; c < classes; ++c) {
      const float s = row[static_cast<size_t>(firstClass + c) * stride];
      if (s > bestScore) bestScore = s, best = c;
    }
    if (!(objectness >= 0) || !(bestScore >= 0)) return;  // scores are probabilities: a negative (or NaN) one is no proposal
    const double confidence = objectness * bestScore;
    if (!(confidence >= options.confidence)) return;
    Detection d;
    d.label = best;
    d.confidence = static_cast<float>(std::min(1.0, confidence));
    if (place(cx, cy, w, h, lb, imageWidth, imageHeight, d.box)) found.push_back(d);
  };
  if (*head == YoloHead::Darknet) {
    // OpenCV's region layer has multiplied the class scores by the objectness already.
    for (const cv::Mat& m : outputs) {
      const cv::Mat rows = m.isContinuous() ? m : m.clone();
      for (int r = 0; r < rows.rows; ++r) {
        const float* row = rows.ptr<float>(r);
        consider(row, 1, row[0] * lb.netWidth, row[1] * lb.netHeight, row[2] * lb.netWidth, row[3] * lb.netHeight, 1.0, 5);
      }
    }
  } else {
    const cv::Mat m = outputs.front().isContinuous() ? outputs.front() : outputs.front().clone();
    const float* data = m.ptr<float>();
    if (*head == YoloHead::YoloV5) {
      const int n = m.size[1], width = m.size[2];
      for (int i = 0; i < n; ++i) {
        const float* row = data + static_cast<size_t>(i) * static_cast<size_t>(width);
        consider(row, 1, row[0], row[1], row[2], row[3], row[4], 5);
      }
    } else {  // YOLOv8: one column per proposal
      const int n = m.size[2];
      for (int i = 0; i < n; ++i) {
        const float* col = data + i;
        const size_t stride = static_cast<size_t>(n);
        consider(col, stride, col[0], col[stride], col[2 * stride], col[3 * stride], 1.0, 4);
      }
    }
  }
  return suppressPerClass(std::move(found), options.nms, options.maxDetections);
}

std::vector<Detection> suppressPerClass(std::vector<Detection> detections, float nms, int maxDetections) {
  // Greedy, most confident first, as OpenCV's NMSBoxes per class, but it stops once maxDetections are kept:
  // each candidate is compared with the kept boxes of its class only, so the work is bounded by
  // candidates × maxDetections (NMSBoxes compares with every kept box: quadratic when, at a large input
  // size, hundreds of thousands of candidates survive).
  std::vector<size_t> order(detections.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return detections[a].confidence > detections[b].confidence; });
  const size_t cap = maxDetections > 0 ? static_cast<size_t>(maxDetections) : detections.size();
  std::map<int, std::vector<Box>> keptOf;  // per class
  std::vector<Detection> kept;
  auto iou = [](const Box& a, const Box& b) {
    const double w = std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x), h = std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y);
    if (w <= 0 || h <= 0) return 0.0;
    const double inter = w * h, uni = a.w * a.h + b.w * b.h - inter;
    return uni > 0 ? inter / uni : 0.0;
  };
  for (size_t i : order) {
    if (kept.size() == cap) break;
    const Detection& d = detections[i];
    std::vector<Box>& same = keptOf[d.label];
    if (std::any_of(same.begin(), same.end(), [&](const Box& k) { return iou(k, d.box) > nms; })) continue;
    same.push_back(d.box);
    kept.push_back(d);
  }
  return kept;
}

}  // namespace ogsgg
