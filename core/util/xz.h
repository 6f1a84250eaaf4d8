#pragma once
// xz (LZMA2) compression through liblzma, for .json.xz datasets and .npy.xz tensors.

#include <string>
#include <string_view>

#include "core/util/result.h"

namespace ogsgg {

Result<std::string> compressXz(std::string_view data, int preset = 6);
/** Decompresses a complete .xz stream; a truncated or corrupt stream is an error. */
Result<std::string> decompressXz(std::string_view data);
bool hasXzMagic(std::string_view data);

}  // namespace ogsgg
