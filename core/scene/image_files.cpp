#include "core/scene/image_files.h"

#include <algorithm>
#include <cctype>
#include <filesystem>

namespace ogsgg {

namespace fs = std::filesystem;

const std::vector<std::string>& imageExtensions() {
  static const std::vector<std::string> kExtensions{".png", ".jpg", ".jpeg", ".bmp", ".tif"};
  return kExtensions;
}

bool isImageFileName(const std::string& name) {
  std::string ext = fs::path(name).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const auto& all = imageExtensions();
  return std::find(all.begin(), all.end(), ext) != all.end();
}

std::string imagesDirBeside(const std::string& dataset) {
  fs::path p(dataset);
  while (!p.empty() && !p.has_filename()) p = p.parent_path();
  return (p.parent_path() / "images").string();
}

Result<std::string> findImage(const std::string& dir, const std::string& id) {
  std::string tried;
  std::error_code ec;
  if (fs::is_regular_file(fs::path(dir) / id, ec)) return (fs::path(dir) / id).string();
  for (const std::string& ext : imageExtensions()) {
    const fs::path p = fs::path(dir) / (id + ext);
    if (fs::is_regular_file(p, ec)) return p.string();
    tried += (tried.empty() ? "" : ", ") + ext;
  }
  return makeFileError(dir, "has no image file for image " + id + " (tried " + id + " with no extension and with " + tried + ")");
}

}  // namespace ogsgg
