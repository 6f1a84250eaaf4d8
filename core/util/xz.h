#pragma once
// xz (LZMA2) compression through liblzma, for .json.xz datasets and .npy.xz tensors.

#include <string>
#include <string_view>

#include "core/util/result.h"

namespace ogsgg {

/** Preset 0-9 as xz's -0..-9. The default, 2, compresses VG-sized JSON ~4.5x at tens of MB/s; 6 (xz's
 *  default) gains ~20% in size at a twentieth of the speed. Uses every core. */
Result<std::string> compressXz(std::string_view data, int preset = 2);
/** Decompresses a complete .xz stream; a truncated or corrupt stream is an error, and so is one that
 *  expands more than 200-fold (beyond 64 MiB): an xz bomb stops as it expands, before memory runs out. */
Result<std::string> decompressXz(std::string_view data);
bool hasXzMagic(std::string_view data);

}  // namespace ogsgg
