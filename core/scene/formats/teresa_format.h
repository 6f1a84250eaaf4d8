#pragma once
// The TERESA dataset layout (DESIGN.md "Formats"), a folder holding:
//   labels.txt     class names, one a line (line number = class id);
//   <id>.txt       one per image, YOLO lines "cls xc yc w h" normalised to the image (640x480);
//   relations.txt  an image id alone on a line opens that image; then lines "Class#n predicate words Class#m",
//                  objects numbered per class in file order from 1, class names without spaces.
// Predicates are named in relations.txt only; their vocabulary is the order of first appearance.

#include "core/scene/formats/dataset_format.h"

namespace ogsgg {

inline constexpr int kTeresaWidth = 640;
inline constexpr int kTeresaHeight = 480;

class TeresaFormat : public DatasetFormat {
 public:
  std::string name() const override { return "teresa"; }
  std::string description() const override { return "TERESA folder"; }
  std::string fileFilter() const override { return "labels.txt"; }
  bool canRead(const std::string& path) const override;
  bool canWrite() const override { return true; }
  /** `path`: the folder, or its labels.txt. */
  Result<Dataset> read(const std::string& path, const DatasetReadOptions& options) const override;
  Status write(const Dataset& dataset, const std::string& path) const override;
};

}  // namespace ogsgg
