#pragma once
// Saves that never leave a half-written file: write to a temporary beside the target,
// flush, then rename over it (rename is atomic on POSIX file systems).

#include <string>
#include <string_view>

#include "core/util/result.h"

namespace ogsgg {

Status writeFileAtomic(const std::string& path, std::string_view bytes);

}  // namespace ogsgg
