#pragma once
// Label Studio's JSON export (DESIGN.md "The field's formats today"): a list of tasks, `data.image` naming the
// image, `annotations[]` one per annotator (`completed_by`), each a `result[]` of `rectanglelabels` regions (x, y,
// width, height in percent of `original_width` / `original_height`, one label) and `relation` results {from_id,
// to_id, direction right|left|bi, labels}. Several annotators are kept apart: one dataset each, named by
// `completed_by` (a number, or the user object's email). Rotated rectangles, regions of other types and relations
// without a label are refused with their field, never guessed; a per-region attribute (a `choices`, `textarea` ...
// result sharing a rectangle's `id`) is passed over. An image's id is the file name of `data.image`
// without folder and extension (and without the 8-hex prefix Label Studio gives an upload, "2b3c4d5e-0007.jpg").
// Written as one annotation a task, with a labelling config (`<RectangleLabels>`, `<Relations>` of the dataset's
// classes and predicates) beside it as <stem>-config.xml, so that a team can go on in Label Studio; that config, when
// it is beside an export, gives the vocabularies their order (so a round trip keeps unused classes too).

#include <string>
#include <vector>


#include "core/scene/formats/dataset_format.h"

namespace ogsgg {

struct AnnotatorDataset {
  std::string annotator;  // completed_by: "1", or "ann@example.org"
  Dataset dataset;        // the images this annotator annotated, in the export's order
};

/** Every annotator's dataset, in the order they first appear; the vocabularies are shared: the labelling config's
 *  <Label> and <Relation> values in its order (`config`, the XML text, may be empty), then every other label seen. */
Result<std::vector<AnnotatorDataset>> parseLabelStudio(const std::string& text, const std::string& name, const std::string& config = "");
/** Reads <stem>-config.xml beside the export too, when there is one. */
Result<std::vector<AnnotatorDataset>> readLabelStudioAnnotators(const std::string& path);
/** One annotator's dataset: `annotator` names it; "" takes the only one, and is an error naming them when there are several. */
Result<Dataset> readLabelStudio(const std::string& path, const std::string& annotator);
std::string labelStudioText(const Dataset& dataset);
std::string labelStudioConfig(const Dataset& dataset);
/** "<stem>-config.xml" beside the export. */
std::string labelStudioConfigPath(const std::string& path);
/** The export and its labelling config, atomically. */
Status writeLabelStudio(const Dataset& dataset, const std::string& path);
/** A JSON list whose first task has "data" and "annotations" (or "predictions"). */
bool looksLikeLabelStudio(const std::string& path);

class LabelStudioFormat : public DatasetFormat {
 public:
  std::string name() const override { return "label-studio"; }
  std::string description() const override { return "Label Studio JSON export"; }
  std::string fileFilter() const override { return "*.json"; }
  bool canRead(const std::string& path) const override { return looksLikeLabelStudio(path); }
  bool canWrite() const override { return true; }
  bool detectsByContent() const override { return true; }
  Result<Dataset> read(const std::string& path, const DatasetReadOptions& options) const override { return readLabelStudio(path, options.annotator); }
  Status write(const Dataset& dataset, const std::string& path) const override { return writeLabelStudio(dataset, path); }
};

}  // namespace ogsgg
