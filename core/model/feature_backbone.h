#pragma once
// Image feature maps for VRD-RANS (OG-SGG §4.1): a C×10×10 map per image, shared by all its pairs.
// Two backbones behind one interface: `builtin`, weight-free and deterministic (colour, texture and
// edge statistics of each cell of a 10×10 grid and of its neighbourhood), and `opencv-dnn`, a Darknet
// cfg+weights or ONNX network the user provides with one named layer tapped and pooled to 10×10
// (e.g. a layer of YOLOv4's backbone, as in the paper).

#include <memory>
#include <string>
#include <vector>

#include "core/util/result.h"

namespace cv {
class Mat;
}

namespace ogsgg {

inline constexpr int kFeatureSide = 10;
inline constexpr int kFeatureCells = kFeatureSide * kFeatureSide;

struct FeatureMap {
  int channels = 0;
  std::vector<float> data;  // channels × 100, channel-major (cell = y·10 + x)
};

struct BackboneSpec {
  std::string kind = "builtin";  // or "opencv-dnn"
  std::string model;             // opencv-dnn: .cfg (Darknet) or .onnx
  std::string weights;           // opencv-dnn, Darknet: .weights
  std::string layer;             // opencv-dnn: the layer whose output is tapped
  int inputSize = 416;           // opencv-dnn: the network's square input side
  int channels = 32;             // the feature map's C (builtin: always 32)

  std::string toJson() const;
  static Result<BackboneSpec> fromJson(const std::string& json);
};

class FeatureBackbone {
 public:
  virtual ~FeatureBackbone() = default;
  virtual int channels() const = 0;
  virtual Result<FeatureMap> features(const cv::Mat& bgrImage) const = 0;
  /** Reads the image file first; a missing or unreadable file is an error naming it. */
  Result<FeatureMap> featuresOfFile(const std::string& path) const;
};

/** The builtin 32-channel backbone (no weights). */
std::unique_ptr<FeatureBackbone> builtinBackbone();
/** Opens the backbone a spec names; an opencv-dnn network is loaded once here. */
Result<std::unique_ptr<FeatureBackbone>> makeBackbone(const BackboneSpec& spec);

/** The 8-bit BGR image of a file, or an error saying it does not exist or cannot be decoded. */
Result<cv::Mat> readImage(const std::string& path);

}  // namespace ogsgg
