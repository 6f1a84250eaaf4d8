#include "app/cli/model_commands.h"

namespace ogsgg::cli {

std::string defaultVectorsPath() { return OGSGG_DATA_DIR "/resources/vectors/wordnet-250.vec"; }

}  // namespace ogsgg::cli
