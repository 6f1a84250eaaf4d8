#include "app/cli/model_commands.h"

#include "core/util/module_path.h"

namespace ogsgg::cli {

std::string defaultVectorsPath() { return dataPath("resources/vectors/wordnet-250.vec"); }

}  // namespace ogsgg::cli
