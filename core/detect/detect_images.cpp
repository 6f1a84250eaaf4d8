#include "core/detect/detect_images.h"

#include <algorithm>
#include <filesystem>
#include <map>

#include "core/image/image_codecs.h"
#include "core/scene/image_files.h"
#include "core/util/text.h"

namespace ogsgg {

int datasetClassOf(const DetectorLabels& labels, int detectorClass, Unmapped unmapped, Vocabulary& classes) {
  if (!labels.known(detectorClass)) return -1;
  if (const int mapped = labels.classFor(detectorClass); mapped >= 0) return mapped;
  return unmapped == Unmapped::Keep ? classes.add(labels.detectorNames[static_cast<size_t>(detectorClass)]) : -1;
}

Result<std::vector<std::string>> imageFilesIn(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return makeFileError(dir, "is not a folder");
  std::vector<std::string> files;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    if (it->is_regular_file(ec) && isImageFileName(it->path().filename().string())) files.push_back(it->path().string());
  if (ec) return makeFileError(dir, "cannot be listed (" + ec.message() + ")");
  if (files.empty()) return makeFileError(dir, "holds no images (" + std::to_string(imageExtensions().size()) + " extensions tried: .png, .jpg, ...)");
  std::sort(files.begin(), files.end(), [](const std::string& x, const std::string& y) { return naturalLess(x, y); });
  return files;
}

Result<Dataset> detectImages(ObjectDetector& detector, const DetectorLabels& labels, const std::vector<std::string>& files, Unmapped unmapped,
                             const RunOptions& run) {
  // Each image's id is its file name without the extension: two files of one id (a.png and a.jpg) would make a
  // dataset no reader accepts, and a name that is not UTF-8 cannot be written as JSON. Both are refused first.
  std::map<std::string, std::string> idOf;
  for (const std::string& file : files) {
    const std::string id = std::filesystem::path(file).stem().string();
    if (invalidUtf8At(id) != std::string::npos) return makeFileError(file, "its name is not UTF-8, so it cannot be an image id: rename it");
    if (id.empty()) return makeFileError(file, "has no name before its extension, so it cannot be an image id");
    if (auto [it, fresh] = idOf.emplace(id, file); !fresh)
      return makeFileError(file, "has the image id \"" + id + "\" of " + it->second + " too (an id is the file name without its extension): rename one");
  }
  Dataset out;
  out.classes = labels.classes;
  for (size_t i = 0; i < files.size(); ++i) {
    auto image = readImageFile(files[i]);
    if (!image) return image.error();
    auto found = detector.detect(*image);
    if (!found) return makeFileError(files[i], found.error().what());
    SceneGraph g;
    g.id = std::filesystem::path(files[i]).stem().string();
    g.width = image->cols;
    g.height = image->rows;
    for (const Detection& d : *found) {
      const int cls = datasetClassOf(labels, d.label, unmapped, out.classes);
      if (cls >= 0) g.objects.push_back({cls, d.box, d.confidence});
    }
    out.images.push_back(std::move(g));
    if (run.progress && !run.progress(i + 1, files.size())) return cancelledError("detection");
  }
  return out;
}

}  // namespace ogsgg
