#include "core/scene/formats/dataset_format.h"

#include <filesystem>

#include "core/scene/formats/coco_relations.h"
#include "core/scene/formats/gqa_tags.h"
#include "core/scene/formats/label_studio.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/scene/formats/psg_json.h"
#include "core/scene/formats/teresa_format.h"
#include "core/scene/formats/vgsgg_h5.h"

namespace ogsgg {

const std::vector<const DatasetFormat*>& datasetFormats() {
  static const OgsggJsonFormat ogsgg;
  static const TeresaFormat teresa;
  static const VgSggFormat vgsgg;
  static const CocoRelationsFormat coco;
  static const PsgJsonFormat psg;
  static const LabelStudioFormat labelStudio;
  static const std::vector<const DatasetFormat*> formats{&ogsgg, &coco, &psg, &labelStudio, &teresa, &vgsgg};
  return formats;
}

const DatasetFormat* datasetFormatByName(const std::string& name) {
  for (const DatasetFormat* f : datasetFormats())
    if (f->name() == name) return f;
  return nullptr;
}

const DatasetFormat* datasetFormatFor(const std::string& path) {
  // The formats told apart by content first: og-sgg JSON takes any other .json.
  for (const DatasetFormat* f : datasetFormats())
    if (f->detectsByContent() && f->canRead(path)) return f;
  for (const DatasetFormat* f : datasetFormats())
    if (!f->detectsByContent() && f->canRead(path)) return f;
  return nullptr;
}

std::string datasetFileFilters(bool writableOnly) {
  std::string out;
  for (const DatasetFormat* f : datasetFormats()) {
    if (writableOnly && !f->canWrite()) continue;
    if (!out.empty()) out += ";;";
    out += f->description() + " (" + f->fileFilter() + ")";
  }
  return out;
}

Result<Dataset> readDataset(const std::string& path, const DatasetReadOptions& options) {
  if (!std::filesystem::exists(path)) return makeFileError(path, "no such file or folder");
  const DatasetFormat* format = datasetFormatFor(path);
  if (!format) {
    std::string names;
    for (const DatasetFormat* f : datasetFormats()) names += (names.empty() ? "" : ", ") + f->description();
    return makeFileError(path, "is not a dataset this program reads (" + names + ")");
  }
  return format->read(path, options);
}

Status writeDataset(const Dataset& dataset, const std::string& path, const std::string& formatName) {
  const DatasetFormat* format = nullptr;
  if (!formatName.empty()) {
    format = datasetFormatByName(formatName);
    if (!format) {
      std::string names;
      for (const DatasetFormat* f : datasetFormats())
        if (f->canWrite()) names += (names.empty() ? "" : ", ") + f->name();
      return makeError("unknown dataset format \"" + formatName + "\" (" + names + ")");
    }
  } else {
    const bool folder = std::filesystem::is_directory(path) || path.ends_with("/") || !std::filesystem::path(path).has_extension();
    format = datasetFormatByName(folder ? "teresa" : "ogsgg-json");
  }
  if (!format->canWrite()) return makeFileError(path, "the " + format->description() + " format is read-only");
  return format->write(dataset, path);
}

}  // namespace ogsgg
