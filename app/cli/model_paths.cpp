#include <filesystem>

#include "app/cli/model_commands.h"
#include "core/scene/image_files.h"

namespace ogsgg::cli {

std::string defaultVectorsPath() { return OGSGG_DATA_DIR "/resources/vectors/wordnet-250.vec"; }

std::string defaultImagesDir(const std::string& dataset) { return imagesDirBeside(dataset); }

}  // namespace ogsgg::cli
