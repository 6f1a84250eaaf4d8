#pragma once
// SGG-Benchmark's COCO with relations (DESIGN.md "The field's formats today"; what SGG-Annotate writes): one JSON
// object per split with COCO's `images`, `categories` and `annotations` (`bbox` [x, y, w, h], global box ids),
// plus `rel_categories` and `rel_annotations` {subject_id, predicate_id, object_id, image_id} over those box ids.
// An image's id is its `file_name` without folder and extension (the studio finds the image file by it), else its
// numeric id. Written with `file_name` "<id>.jpg", the og-sgg `tags` of an image as an extra "tags" object (other
// readers ignore it) and a box's detector score as "score", so a round trip keeps everything a dataset holds.

#include <string>

#include "core/scene/formats/dataset_format.h"

namespace ogsgg {

Result<Dataset> parseCocoRelations(const std::string& text, const std::string& name);
Result<Dataset> readCocoRelations(const std::string& path);
Status writeCocoRelations(const Dataset& dataset, const std::string& path);
/** The text writeCocoRelations writes (for tests and Python). */
std::string cocoRelationsText(const Dataset& dataset);
/** A JSON object with "rel_categories" or "rel_annotations" near its start, or COCO's "images" and "categories". */
bool looksLikeCocoRelations(const std::string& path);

class CocoRelationsFormat : public DatasetFormat {
 public:
  std::string name() const override { return "sgg-coco"; }
  std::string description() const override { return "SGG-Benchmark COCO with relations"; }
  std::string fileFilter() const override { return "*.json"; }
  bool canRead(const std::string& path) const override { return looksLikeCocoRelations(path); }
  bool canWrite() const override { return true; }
  bool detectsByContent() const override { return true; }
  Result<Dataset> read(const std::string& path, const DatasetReadOptions&) const override { return readCocoRelations(path); }
  Status write(const Dataset& dataset, const std::string& path) const override { return writeCocoRelations(dataset, path); }
};

}  // namespace ogsgg
