#pragma once
// NumPy .npy files (format version 1.0), the array format of the paper's tensors and scores.

#include <cstdint>
#include <string>
#include <vector>

namespace ogsgg {

/** Serialises a C-order boolean array ('|b1') of the given shape. values.size() must equal the product of shape. */
std::string encodeNpyBool(const std::vector<uint8_t>& values, const std::vector<size_t>& shape);

}  // namespace ogsgg
