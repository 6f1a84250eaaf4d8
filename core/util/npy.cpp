#include "core/util/npy.h"

#include <cassert>
#include <cctype>
#include <charconv>
#include <cstring>

#include "core/util/text.h"

namespace ogsgg {

std::string npyHeader(std::string_view descr, const std::vector<size_t>& shape) {
  std::string dims;
  for (size_t i = 0; i < shape.size(); ++i) {
    if (i) dims += ", ";
    dims += std::to_string(shape[i]);
  }
  if (shape.size() == 1) dims += ",";
  std::string header = "{'descr': '" + std::string(descr) + "', 'fortran_order': False, 'shape': (" + dims + "), }";
  const size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header.push_back('\n');
  std::string out("\x93NUMPY\x01\x00", 8);
  out.push_back(static_cast<char>(header.size() & 0xFF));
  out.push_back(static_cast<char>((header.size() >> 8) & 0xFF));
  return out + header;
}

namespace {

[[maybe_unused]] size_t product(const std::vector<size_t>& shape) {
  size_t total = 1;
  for (size_t d : shape) total *= d;
  return total;
}

}  // namespace

std::string encodeNpyFloat32(const std::vector<float>& values, const std::vector<size_t>& shape) {
  assert(product(shape) == values.size());
  std::string out = npyHeader("<f4", shape);
  const size_t at = out.size();
  out.resize(at + values.size() * 4);
  std::memcpy(out.data() + at, values.data(), values.size() * 4);  // x86/ARM hosts are little-endian
  return out;
}

Result<NpyHeaderInfo> readNpyHeaderInfo(std::string_view bytes, const std::string& name) {
  if (bytes.size() < 10 || bytes.substr(0, 6) != std::string_view("\x93NUMPY", 6)) return makeFileError(name, "is not a .npy array");
  const int major = static_cast<unsigned char>(bytes[6]);
  size_t headerLen = 0, start = 0;
  if (major == 1) {
    headerLen = static_cast<unsigned char>(bytes[8]) | (static_cast<size_t>(static_cast<unsigned char>(bytes[9])) << 8);
    start = 10;
  } else if (major == 2 || major == 3) {
    if (bytes.size() < 12) return makeFileError(name, "has a truncated .npy header");
    for (int i = 0; i < 4; ++i) headerLen |= static_cast<size_t>(static_cast<unsigned char>(bytes[8 + i])) << (8 * i);
    start = 12;
  } else {
    return makeFileError(name, "has .npy format version " + std::to_string(major) + " (1 to 3 are read)");
  }
  if (bytes.size() < start + headerLen) return makeFileError(name, "has a truncated .npy header");
  const std::string header(bytes.substr(start, headerLen));
  auto value = [&](const std::string& key) -> std::string {
    const size_t k = header.find("'" + key + "'");
    if (k == std::string::npos) return {};
    size_t v = header.find(':', k);
    if (v == std::string::npos) return {};
    ++v;
    while (v < header.size() && header[v] == ' ') ++v;
    if (v < header.size() && header[v] == '(') return header.substr(v, header.find(')', v) - v + 1);
    if (v < header.size() && header[v] == '\'') return header.substr(v + 1, header.find('\'', v + 1) - v - 1);
    size_t e = v;
    while (e < header.size() && header[e] != ',' && header[e] != '}') ++e;
    return header.substr(v, e - v);
  };
  const std::string descr = value("descr"), fortran = value("fortran_order"), shapeText = value("shape");
  NpyHeaderInfo l;
  if (descr == "<f4" || descr == "=f4") l.width = 4;
  else if (descr == "<f8" || descr == "=f8") l.width = 8;
  else return makeFileError(name, "holds dtype '" + descr + "'; little-endian float32 or float64 is expected");
  // The shape tuple: "(a, b, ...)" of non-negative integers, nothing else. Every product is checked,
  // so a claimed shape can never wrap round or ask for more memory than the file holds.
  if (shapeText.size() < 2 || shapeText.front() != '(' || shapeText.back() != ')')
    return makeFileError(name, "has a .npy header without a shape tuple");
  uint64_t count = 1;
  bool overflow = false;
  size_t pos = 1;
  while (pos + 1 < shapeText.size()) {
    while (pos + 1 < shapeText.size() && (shapeText[pos] == ' ' || shapeText[pos] == ',')) ++pos;
    if (pos + 1 >= shapeText.size()) break;
    uint64_t d = 0;
    auto [end, ec] = std::from_chars(shapeText.data() + pos, shapeText.data() + shapeText.size() - 1, d);
    if (ec != std::errc() || end == shapeText.data() + pos)
      return makeFileError(name, "has a .npy shape " + printable(shapeText, 60) + " that is not a tuple of non-negative integers");
    pos = static_cast<size_t>(end - shapeText.data());
    l.shape.push_back(static_cast<size_t>(d));
    overflow = overflow || __builtin_mul_overflow(count, d, &count);
  }
  uint64_t need = 0;
  overflow = overflow || __builtin_mul_overflow(count, static_cast<uint64_t>(l.width), &need);
  if (overflow) return makeFileError(name, "has a .npy shape " + printable(shapeText, 60) + " whose size overflows");
  l.dataStart = start + headerLen;
  l.count = count;
  l.dataBytes = need;
  l.fortran = fortran == "True";
  return l;
}

Result<NpyArray> decodeNpyFloat(std::string_view bytes, const std::string& name) {
  auto layout = readNpyHeaderInfo(bytes, name);
  if (!layout) return layout.error();
  const std::string_view bodyView = bytes.substr(layout->dataStart);
  if (bodyView.size() != layout->dataBytes) {
    std::string shape = "(";
    for (size_t i = 0; i < layout->shape.size(); ++i) shape += (i ? ", " : "") + std::to_string(layout->shape[i]);
    shape += layout->shape.size() == 1 ? ",)" : ")";
    return makeFileError(name, "holds " + std::to_string(bodyView.size()) + " data bytes, but its shape " + shape + " needs " + std::to_string(layout->dataBytes));
  }
  NpyArray a;
  a.shape = layout->shape;
  const uint64_t count = layout->count;
  const size_t width = layout->width;
  const bool fortranOrder = layout->fortran;
  const std::string_view body = bodyView;
  a.data.resize(count);
  if (width == 4) {
    if (count) std::memcpy(a.data.data(), body.data(), count * 4);  // an empty array has no data pointer to copy to
  } else {
    for (size_t i = 0; i < count; ++i) {
      double d;
      std::memcpy(&d, body.data() + 8 * i, 8);
      a.data[i] = static_cast<float>(d);
    }
  }
  if (fortranOrder && a.shape.size() == 2) {  // column-major: transpose into C order
    std::vector<float> c(count);
    const size_t rows = a.shape[0], cols = a.shape[1];
    for (size_t r = 0; r < rows; ++r)
      for (size_t k = 0; k < cols; ++k) c[r * cols + k] = a.data[k * rows + r];
    a.data = std::move(c);
  }
  return a;
}

std::string encodeNpyBool(const std::vector<uint8_t>& values, const std::vector<size_t>& shape) {
  assert(product(shape) == values.size());
  std::string out = npyHeader("|b1", shape);
  out.reserve(out.size() + values.size());
  for (uint8_t v : values) out.push_back(v ? 1 : 0);
  return out;
}

}  // namespace ogsgg
