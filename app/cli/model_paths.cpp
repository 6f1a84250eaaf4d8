#include <filesystem>

#include "app/cli/model_commands.h"

namespace ogsgg::cli {

std::string defaultVectorsPath() { return OGSGG_DATA_DIR "/resources/vectors/wordnet-250.vec"; }

std::string defaultImagesDir(const std::string& dataset) {
  std::filesystem::path p(dataset);
  while (!p.empty() && !p.has_filename()) p = p.parent_path();  // "folder/" names the folder
  return (p.parent_path() / "images").string();
}

}  // namespace ogsgg::cli
