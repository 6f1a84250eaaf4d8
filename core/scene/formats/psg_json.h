#pragma once
// OpenPSG's psg.json (DESIGN.md "The field's formats today"): `thing_classes` and `stuff_classes` (the class ids
// of the boxes index their concatenation), `predicate_classes`, `data[]` with `annotations[].bbox` [x1, y1, x2, y2]
// (bbox_mode 0; 1, [x, y, w, h], is read too), `category_id`, and `relations` [[s, o, p]] over the image's
// annotations; `test_image_ids` is the split (DatasetSplit::Test reads those images, Train the others, All every
// one). An image's id is its `file_name` without folder and extension, else its `image_id`. Not read, and not
// written: the panoptic masks (`pan_seg_file_name`, `segments_info`) and any other field; a detector score of a box
// is not written either (PSG has none). Written with every class as a thing class, `test_image_ids` empty, and an
// image's og-sgg tags as an extra "tags" object.

#include <string>

#include "core/scene/formats/dataset_format.h"

namespace ogsgg {

Result<Dataset> parsePsgJson(const std::string& text, const std::string& name, DatasetSplit split = DatasetSplit::All);
Result<Dataset> readPsgJson(const std::string& path, DatasetSplit split);
Status writePsgJson(const Dataset& dataset, const std::string& path);
/** The text writePsgJson writes (for tests and the fuzz target). */
std::string psgJsonText(const Dataset& dataset);
/** A JSON object with "thing_classes" or "predicate_classes" near its start. */
bool looksLikePsgJson(const std::string& path);

class PsgJsonFormat : public DatasetFormat {
 public:
  std::string name() const override { return "psg"; }
  std::string description() const override { return "OpenPSG psg.json"; }
  std::string fileFilter() const override { return "*.json"; }
  bool canRead(const std::string& path) const override { return looksLikePsgJson(path); }
  bool canWrite() const override { return true; }
  bool detectsByContent() const override { return true; }
  Result<Dataset> read(const std::string& path, const DatasetReadOptions& options) const override { return readPsgJson(path, options.split); }
  Status write(const Dataset& dataset, const std::string& path) const override { return writePsgJson(dataset, path); }
};

}  // namespace ogsgg
