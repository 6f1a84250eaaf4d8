#pragma once
// Dataset file formats behind one interface, registered in one table that also builds file-dialog
// filters (STYLE.md "Formats"). Readers reject inconsistent input with the file and the field.

#include <memory>
#include <string>
#include <vector>

#include "core/scene/dataset.h"
#include "core/util/result.h"

namespace ogsgg {

enum class DatasetSplit { Train, Test, All };

struct DatasetReadOptions {
  std::string namesPath;       // og-sgg JSON: the names file (default: beside the dataset)
  DatasetSplit split = DatasetSplit::Train;  // VG-SGG: which rows of the h5 `split` array
  std::string dictsPath;       // VG-SGG: VG-SGG-dicts.json (default: beside the h5)
  std::string imageDataPath;   // VG-SGG: image_data.json (default: beside the h5)
  std::string annotator;       // Label Studio: whose annotations (completed_by); "" when the export has one annotator
};

class DatasetFormat {
 public:
  virtual ~DatasetFormat() = default;
  virtual std::string name() const = 0;         // "ogsgg-json", "teresa", "vg-sgg"
  virtual std::string description() const = 0;  // for humans and file dialogs
  virtual std::string fileFilter() const = 0;    // "*.json *.json.xz"
  virtual bool canRead(const std::string& path) const = 0;
  virtual bool canWrite() const { return false; }
  /** Told apart from other files of its extension by what the file holds (tried before the others). */
  virtual bool detectsByContent() const { return false; }
  virtual Result<Dataset> read(const std::string& path, const DatasetReadOptions& options) const = 0;
  /** Writes atomically (each file written whole, then renamed into place). */
  // Inline on purpose: an out-of-line virtual would anchor this class's vtable in the registry's
  // object file, and every reader of one format would then link every format (HDF5 with them).
  virtual Status write(const Dataset&, const std::string& path) const {
    return makeFileError(path, "the " + description() + " format is read-only");
  }
};

/** Every format, in the order file dialogs list them (datasetFormatFor tries those detected by content first). */
const std::vector<const DatasetFormat*>& datasetFormats();
const DatasetFormat* datasetFormatByName(const std::string& name);
/** The first format that can read `path`, or nullptr. */
const DatasetFormat* datasetFormatFor(const std::string& path);
/** "og-sgg JSON (*.json *.json.xz);;TERESA folder (labels.txt);;..." */
std::string datasetFileFilters(bool writableOnly);

Result<Dataset> readDataset(const std::string& path, const DatasetReadOptions& options = {});
/** Writes with the named format, or by path: a folder (or a name without extension) is TERESA, anything else og-sgg JSON. */
Status writeDataset(const Dataset& dataset, const std::string& path, const std::string& formatName = "");

}  // namespace ogsgg
