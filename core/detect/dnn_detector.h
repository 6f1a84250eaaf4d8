#pragma once
// A YOLO detector run through OpenCV's dnn module: Darknet YOLOv3/v4 (`.cfg` + `.weights`) or an ONNX
// export with a YOLOv5- or YOLOv8-style head (told apart by the output's shape). The image is letterboxed
// into the network input; one forward pass at a time (OpenCV's Net is not reentrant; it threads inside).

#include <memory>
#include <string>
#include <vector>

#include "core/detect/detection.h"
#include "core/detect/yolo_decoder.h"

namespace ogsgg {

struct DetectorOptions {
  std::string model;    // .cfg (Darknet, with `weights`) or .onnx
  std::string weights;  // Darknet .weights
  std::string names;    // class names file, one a line
  int inputWidth = 0, inputHeight = 0;  // 0: the .cfg's [net] width / height, 640 for ONNX
  DecodeOptions decode;
  /** The first bad field, named (as the other options structs' check() do). */
  Status check() const;
};

class DnnDetector : public ObjectDetector {
 public:
  /** Loads and runs the network once on a grey image, so a layer or shape mismatch is an error here, naming the file. */
  static Result<std::unique_ptr<DnnDetector>> load(const DetectorOptions& options);
  ~DnnDetector() override;

  const std::vector<std::string>& classNames() const override { return m_names; }
  Result<std::vector<Detection>> detect(const cv::Mat& bgr) override;
  YoloHead head() const { return m_head; }
  int inputWidth() const { return m_width; }
  int inputHeight() const { return m_height; }

 private:
  DnnDetector() = default;
  struct Net;
  std::unique_ptr<Net> m_net;
  std::vector<std::string> m_names;
  std::string m_file;
  DecodeOptions m_decode;
  YoloHead m_head = YoloHead::Darknet;
  int m_width = 0, m_height = 0;
};

}  // namespace ogsgg
