#pragma once
// The og-sgg JSON format (DESIGN.md "Formats"): a list of images
//   {id, w, h, objs:[{v, bb:[x,y,w,h]}], rels:[{si, sv, di, dv, v:[p...]}]}
// plus a names file {objs:[...], attrs:[], rels:[...]}. Plain or .xz compressed.
// Parsing uses simdjson (hundreds of MB/s); writing formats numbers with std::to_chars.

#include <string>

#include "core/scene/formats/dataset_format.h"
#include "core/util/buffered_output.h"

namespace ogsgg {

/** The names file beside a dataset file: "<stem>-names.json" (the paper's naming, "teresa-test.json" ->
 *  "teresa-names.json" too) if present, else "names.json" in the same folder. */
std::string defaultNamesPath(const std::string& datasetPath);
/** The path without its ".json" / ".json.xz" / ".xz" ending ("dir/vg-train.json.xz" -> "dir/vg-train"). */
std::string withoutDatasetExtension(const std::string& path);
/** The names file the writer puts beside `datasetPath`: "<stem>-names.json". */
std::string namesPathFor(const std::string& datasetPath);

/** Reads a dataset and its names file. Every inconsistency is an error naming the file and the field. */
Result<Dataset> readOgsggJson(const std::string& datasetPath, const std::string& namesPath);
Result<Dataset> parseOgsggJson(const std::string& datasetText, const std::string& namesText,
                               const std::string& datasetName, const std::string& namesName);

std::string writeOgsggJsonImages(const Dataset& dataset);
/** The same text, streamed image by image (a file or the standard output). */
void writeOgsggJsonImages(const Dataset& dataset, BufferedOutput& out);
std::string writeOgsggJsonNames(const Dataset& dataset);
/** Writes both files atomically; a path ending in .xz is compressed (in memory), plain JSON is streamed. */
Status writeOgsggJson(const Dataset& dataset, const std::string& datasetPath, const std::string& namesPath);

class OgsggJsonFormat : public DatasetFormat {
 public:
  std::string name() const override { return "ogsgg-json"; }
  std::string description() const override { return "og-sgg JSON"; }
  std::string fileFilter() const override { return "*.json *.json.xz"; }
  bool canRead(const std::string& path) const override;
  bool canWrite() const override { return true; }
  Result<Dataset> read(const std::string& path, const DatasetReadOptions& options) const override;
  Status write(const Dataset& dataset, const std::string& path) const override;
};

}  // namespace ogsgg
