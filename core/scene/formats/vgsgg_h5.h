#pragma once
// VG-SGG (DESIGN.md "Formats"): VG-SGG.h5 + VG-SGG-dicts.json + image_data.json, read only.
// Boxes come as cx, cy, w, h scaled so the image's longer side is 1024; they are converted to
// pixels of the image and clamped to it. image_data.json is aligned with the h5 rows after
// dropping the image ids VG-SGG leaves out (1592, 1722, 4616, 4617).

#include <vector>

#include "core/scene/formats/dataset_format.h"

namespace ogsgg {

inline constexpr long long kVgSggDroppedImageIds[] = {1592, 1722, 4616, 4617};

struct VgSggReport {
  std::vector<long long> droppedImageIds;  // ids of image_data.json not in the h5 (the four above when present)
  size_t imagesRead = 0;
  size_t imagesOtherSplit = 0;             // rows skipped by the train/test selection
  size_t boxesClamped = 0;                 // boxes that crossed the image border
};

Result<Dataset> readVgSgg(const std::string& h5Path, const DatasetReadOptions& options, VgSggReport* report = nullptr);

class VgSggFormat : public DatasetFormat {
 public:
  std::string name() const override { return "vg-sgg"; }
  std::string description() const override { return "VG-SGG (h5 + dicts + image_data)"; }
  std::string fileFilter() const override { return "*.h5"; }
  bool canRead(const std::string& path) const override;
  Result<Dataset> read(const std::string& path, const DatasetReadOptions& options) const override;
};

}  // namespace ogsgg
