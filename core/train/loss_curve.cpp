#include "core/train/loss_curve.h"

#include <algorithm>
#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "core/image/image_codecs.h"
#include "core/util/atomic_file.h"

namespace ogsgg {

Status writeLossCurvePng(const std::vector<EpochReport>& epochs, const std::string& path) {
  const int W = 640, H = 400, left = 60, right = 20, top = 30, bottom = 50;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  double lo = 1e300, hi = -1e300;
  for (const EpochReport& e : epochs) {
    lo = std::min({lo, e.trainLoss, e.valLoss});
    hi = std::max({hi, e.trainLoss, e.valLoss});
  }
  if (epochs.empty()) lo = 0, hi = 1;
  if (hi - lo < 1e-9) hi = lo + 1;
  const int n = std::max<int>(2, static_cast<int>(epochs.size()));
  auto px = [&](int epoch) { return left + (W - left - right) * (epoch - 1) / (n - 1); };
  auto py = [&](double loss) { return top + static_cast<int>((H - top - bottom) * (hi - loss) / (hi - lo)); };
  cv::rectangle(img, {left, top}, {W - right, H - bottom}, cv::Scalar(180, 180, 180), 1);
  char buf[64];
  for (int k = 0; k <= 4; ++k) {
    const double v = lo + (hi - lo) * k / 4;
    std::snprintf(buf, sizeof buf, "%.3f", v);
    cv::putText(img, buf, {4, py(v) + 4}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(80, 80, 80), 1, cv::LINE_AA);
  }
  for (size_t i = 1; i < epochs.size(); ++i) {
    cv::line(img, {px(static_cast<int>(i)), py(epochs[i - 1].trainLoss)}, {px(static_cast<int>(i) + 1), py(epochs[i].trainLoss)}, cv::Scalar(200, 90, 30), 2, cv::LINE_AA);
    cv::line(img, {px(static_cast<int>(i)), py(epochs[i - 1].valLoss)}, {px(static_cast<int>(i) + 1), py(epochs[i].valLoss)}, cv::Scalar(30, 120, 230), 2, cv::LINE_AA);
  }
  for (size_t i = 0; i < epochs.size(); ++i) {
    cv::circle(img, {px(static_cast<int>(i) + 1), py(epochs[i].trainLoss)}, 3, cv::Scalar(200, 90, 30), cv::FILLED);
    cv::circle(img, {px(static_cast<int>(i) + 1), py(epochs[i].valLoss)}, 3, cv::Scalar(30, 120, 230), cv::FILLED);
  }
  cv::putText(img, "epoch", {W / 2 - 20, H - 15}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  cv::putText(img, "train loss", {left + 10, top - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(200, 90, 30), 1, cv::LINE_AA);
  cv::putText(img, "validation loss", {left + 120, top - 10}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(30, 120, 230), 1, cv::LINE_AA);
  auto png = encodePng(img);
  if (!png) return makeFileError(path, png.error().message);
  return writeFileAtomic(path, std::string_view(reinterpret_cast<const char*>(png->data()), png->size()));
}

}  // namespace ogsgg
