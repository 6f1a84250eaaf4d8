#include "core/model/feature_backbone.h"

#include <array>
#include <cmath>
#include <filesystem>

#include <nlohmann/json.hpp>
#include <opencv2/dnn.hpp>
#include <opencv2/imgproc.hpp>

#include "core/image/image_codecs.h"
#include "core/util/json_document.h"

namespace ogsgg {
namespace {

namespace fs = std::filesystem;

constexpr int kBuiltinCell = 16;              // pixels per cell after resizing
constexpr int kBuiltinBase = 16;              // statistics per cell
constexpr int kBuiltinChannels = 2 * kBuiltinBase;  // the cell's own and its 3×3 neighbourhood's

// Per cell: mean and spread of L, a, b; an 8-bin histogram of gradient orientation weighted by
// magnitude; mean gradient magnitude; share of edge pixels. All roughly within [0, 1].
class BuiltinBackbone : public FeatureBackbone {
 public:
  int channels() const override { return kBuiltinChannels; }
  Result<FeatureMap> features(const cv::Mat& image) const override {
    if (image.empty()) return makeError("the image is empty");
    const int side = kFeatureSide * kBuiltinCell;
    cv::Mat small, lab, gray, gx, gy, mag, angle, edges;
    cv::resize(image, small, cv::Size(side, side), 0, 0, cv::INTER_AREA);
    cv::cvtColor(small, lab, cv::COLOR_BGR2Lab);
    cv::cvtColor(small, gray, cv::COLOR_BGR2GRAY);
    cv::Sobel(gray, gx, CV_32F, 1, 0);
    cv::Sobel(gray, gy, CV_32F, 0, 1);
    cv::cartToPolar(gx, gy, mag, angle);
    cv::Canny(gray, edges, 60, 140);
    std::vector<std::array<float, kBuiltinBase>> cell(kFeatureCells);
    const float area = kBuiltinCell * kBuiltinCell;
    for (int cy = 0; cy < kFeatureSide; ++cy)
      for (int cx = 0; cx < kFeatureSide; ++cx) {
        std::array<float, kBuiltinBase>& f = cell[static_cast<size_t>(cy * kFeatureSide + cx)];
        f.fill(0.f);
        const cv::Rect r(cx * kBuiltinCell, cy * kBuiltinCell, kBuiltinCell, kBuiltinCell);
        cv::Scalar mean, dev;
        cv::meanStdDev(lab(r), mean, dev);
        for (int c = 0; c < 3; ++c) {
          f[static_cast<size_t>(c)] = static_cast<float>(mean[c] / 255.0);
          f[static_cast<size_t>(3 + c)] = static_cast<float>(dev[c] / 128.0);
        }
        float magSum = 0, edgeCount = 0;
        for (int y = r.y; y < r.y + r.height; ++y)
          for (int x = r.x; x < r.x + r.width; ++x) {
            const float m = mag.at<float>(y, x);
            const float a = std::fmod(angle.at<float>(y, x), static_cast<float>(CV_PI));  // unsigned orientation
            const int bin = std::min(7, static_cast<int>(a / static_cast<float>(CV_PI) * 8.f));
            f[static_cast<size_t>(6 + bin)] += m;
            magSum += m;
            edgeCount += edges.at<uchar>(y, x) ? 1.f : 0.f;
          }
        const float norm = 1.f / (area * 1020.f);  // Sobel magnitudes reach 4·255
        for (int b = 0; b < 8; ++b) f[static_cast<size_t>(6 + b)] *= 8.f * norm;
        f[14] = magSum * norm;
        f[15] = edgeCount / area;
      }
    FeatureMap out;
    out.channels = kBuiltinChannels;
    out.data.assign(static_cast<size_t>(kBuiltinChannels * kFeatureCells), 0.f);
    for (int cy = 0; cy < kFeatureSide; ++cy)
      for (int cx = 0; cx < kFeatureSide; ++cx) {
        const int at = cy * kFeatureSide + cx;
        std::array<float, kBuiltinBase> context{};
        int count = 0;
        for (int y = std::max(0, cy - 1); y <= std::min(kFeatureSide - 1, cy + 1); ++y)
          for (int x = std::max(0, cx - 1); x <= std::min(kFeatureSide - 1, cx + 1); ++x, ++count)
            for (int k = 0; k < kBuiltinBase; ++k) context[static_cast<size_t>(k)] += cell[static_cast<size_t>(y * kFeatureSide + x)][static_cast<size_t>(k)];
        for (int k = 0; k < kBuiltinBase; ++k) {
          out.data[static_cast<size_t>(k * kFeatureCells + at)] = cell[static_cast<size_t>(at)][static_cast<size_t>(k)];
          out.data[static_cast<size_t>((kBuiltinBase + k) * kFeatureCells + at)] = context[static_cast<size_t>(k)] / static_cast<float>(count);
        }
      }
    return out;
  }
};

class DnnBackbone : public FeatureBackbone {
 public:
  DnnBackbone(cv::dnn::Net net, BackboneSpec spec) : m_net(std::move(net)), m_spec(std::move(spec)) {}
  int channels() const override { return m_spec.channels; }
  Result<FeatureMap> features(const cv::Mat& image) const override {
    if (image.empty()) return makeError("the image is empty");
    cv::Mat out;
    try {
      const cv::Mat blob = cv::dnn::blobFromImage(image, 1.0 / 255.0, cv::Size(m_spec.inputSize, m_spec.inputSize), cv::Scalar(), true, false);
      m_net.setInput(blob);
      out = m_net.forward(m_spec.layer);
    } catch (const cv::Exception& e) {
      return makeError(m_spec.model + ": running the network to layer \"" + m_spec.layer + "\" failed: " + e.what());
    }
    if (out.dims != 4 || out.size[0] != 1) return makeError(m_spec.model + ": layer \"" + m_spec.layer + "\" does not give a 1×C×H×W map");
    const int C = out.size[1], H = out.size[2], W = out.size[3];
    if (C != m_spec.channels)
      return makeError(m_spec.model + ": layer \"" + m_spec.layer + "\" has " + std::to_string(C) + " channels; the model expects " +
                       std::to_string(m_spec.channels));
    FeatureMap f;
    f.channels = C;
    f.data.resize(static_cast<size_t>(C * kFeatureCells));
    for (int c = 0; c < C; ++c) {
      const cv::Mat plane(H, W, CV_32F, out.ptr<float>(0, c));
      cv::Mat pooled(kFeatureSide, kFeatureSide, CV_32F, f.data.data() + static_cast<size_t>(c * kFeatureCells));
      cv::resize(plane, pooled, pooled.size(), 0, 0, H >= kFeatureSide && W >= kFeatureSide ? cv::INTER_AREA : cv::INTER_LINEAR);
    }
    return f;
  }

 private:
  mutable cv::dnn::Net m_net;  // forward() changes the net's internal buffers
  BackboneSpec m_spec;
};

}  // namespace

std::string BackboneSpec::toJson() const {
  nlohmann::json j{{"kind", kind}, {"channels", channels}};
  if (kind == "opencv-dnn") {
    j["model"] = model;
    j["weights"] = weights;
    j["layer"] = layer;
    j["input_size"] = inputSize;
  }
  return j.dump();
}

Result<BackboneSpec> BackboneSpec::fromJson(const std::string& text) {
  BackboneSpec s;
  try {
    const auto j = nlohmann::json::parse(text);
    s.kind = j.at("kind").get<std::string>();
    s.channels = j.at("channels").get<int>();
    s.model = j.value("model", "");
    s.weights = j.value("weights", "");
    s.layer = j.value("layer", "");
    s.inputSize = j.value("input_size", 416);
  } catch (const std::exception& e) {
    return makeError("the backbone description is not readable: " + jsonAccessError(e));
  }
  if (s.kind != "builtin" && s.kind != "opencv-dnn") return makeError("backbone \"" + s.kind + "\" is not one of builtin, opencv-dnn");
  if (s.kind == "builtin" && s.channels != kBuiltinChannels)
    return makeError("the builtin backbone has " + std::to_string(kBuiltinChannels) + " channels, not " + std::to_string(s.channels));
  return s;
}

Result<FeatureMap> FeatureBackbone::featuresOfFile(const std::string& path) const {
  auto image = readImage(path);
  if (!image) return image.error();
  auto f = features(*image);
  if (!f) return makeFileError(path, f.error().message);
  return f;
}

std::unique_ptr<FeatureBackbone> builtinBackbone() { return std::make_unique<BuiltinBackbone>(); }

Result<std::unique_ptr<FeatureBackbone>> makeBackbone(const BackboneSpec& spec) {
  if (spec.kind == "builtin") return builtinBackbone();
  if (spec.kind != "opencv-dnn") return makeError("backbone \"" + spec.kind + "\" is not one of builtin, opencv-dnn");
  if (spec.model.empty() || spec.layer.empty()) return makeError("the opencv-dnn backbone needs a network file and a layer name");
  for (const std::string& f : {spec.model, spec.weights})
    if (!f.empty() && !fs::exists(f)) return makeFileError(f, "does not exist (a backbone network file)");
  cv::dnn::Net net;
  try {
    net = cv::dnn::readNet(spec.weights.empty() ? spec.model : spec.weights, spec.weights.empty() ? std::string() : spec.model);
  } catch (const cv::Exception& e) {
    return makeFileError(spec.model, std::string("is not a network OpenCV's dnn module can read: ") + e.what());
  }
  if (net.empty()) return makeFileError(spec.model, "is not a network OpenCV's dnn module can read");
  const std::vector<std::string> names = net.getLayerNames();
  if (std::find(names.begin(), names.end(), spec.layer) == names.end()) {
    std::string list;
    for (size_t i = 0; i < names.size() && i < 12; ++i) list += (i ? ", " : "") + names[i];
    return makeFileError(spec.model, "has no layer \"" + spec.layer + "\" (its layers: " + list + (names.size() > 12 ? ", …" : "") + ")");
  }
  net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
  return std::unique_ptr<FeatureBackbone>(std::make_unique<DnnBackbone>(std::move(net), spec));
}

Result<cv::Mat> readImage(const std::string& path) { return readImageFile(path); }

}  // namespace ogsgg
