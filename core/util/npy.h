#pragma once
// NumPy .npy files (format version 1.0), the array format of the paper's tensors and scores.

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "core/util/result.h"

namespace ogsgg {

/** The .npy 1.0 preamble and header for a C-order array of dtype `descr` ('|b1', '<f4', ...); the data follows it. */
std::string npyHeader(std::string_view descr, const std::vector<size_t>& shape);
/** Serialises a C-order boolean array ('|b1') of the given shape. values.size() must equal the product of shape. */
std::string encodeNpyBool(const std::vector<uint8_t>& values, const std::vector<size_t>& shape);
/** Serialises a C-order little-endian float32 array ('<f4'). */
std::string encodeNpyFloat32(const std::vector<float>& values, const std::vector<size_t>& shape);

/** A numeric array read from .npy, converted to float, in C order. */
struct NpyArray {
  std::vector<size_t> shape;
  std::vector<float> data;
};

/** What a .npy header says: where the data starts, the element width, the shape, and so the bytes the data needs. */
struct NpyHeaderInfo {
  size_t dataStart = 0, width = 0;
  std::vector<size_t> shape;
  uint64_t count = 0, dataBytes = 0;
  bool fortran = false;
};
/** The header alone, from the first bytes of a file (the whole header must be among them): a caller can check
 *  the size a shape claims before it reads, or inflates, the data. */
Result<NpyHeaderInfo> readNpyHeaderInfo(std::string_view prefix, const std::string& name);

/** Reads .npy versions 1-3 holding little-endian float32 or float64 (C or Fortran order); `name` is for messages. */
Result<NpyArray> decodeNpyFloat(std::string_view bytes, const std::string& name);

}  // namespace ogsgg
