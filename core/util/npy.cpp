#include "core/util/npy.h"

#include <cassert>

namespace ogsgg {

std::string encodeNpyBool(const std::vector<uint8_t>& values, const std::vector<size_t>& shape) {
  size_t count = 1;
  std::string dims;
  for (size_t i = 0; i < shape.size(); ++i) {
    count *= shape[i];
    if (i) dims += ", ";
    dims += std::to_string(shape[i]);
  }
  if (shape.size() == 1) dims += ",";  // Python's one-element tuple
  assert(count == values.size());
  (void)count;
  std::string header = "{'descr': '|b1', 'fortran_order': False, 'shape': (" + dims + "), }";
  // Magic (6) + version (2) + header length (2) + header, padded with spaces to a multiple of 64, ending in '\n'.
  const size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header.push_back('\n');
  std::string out("\x93NUMPY\x01\x00", 8);
  out.push_back(static_cast<char>(header.size() & 0xFF));
  out.push_back(static_cast<char>((header.size() >> 8) & 0xFF));
  out += header;
  out.reserve(out.size() + values.size());
  for (uint8_t v : values) out.push_back(v ? 1 : 0);
  return out;
}

}  // namespace ogsgg
