#include "core/model/safetensors.h"

#include <cmath>
#include <cstring>

#include <nlohmann/json.hpp>

#include "core/util/atomic_file.h"
#include "core/util/text.h"

namespace ogsgg {
namespace {

float halfToFloat(uint16_t h) {
  const uint32_t sign = static_cast<uint32_t>(h & 0x8000) << 16;
  uint32_t exp = (h >> 10) & 0x1F, mant = h & 0x3FF;
  uint32_t bits;
  if (exp == 0) {
    if (mant == 0) bits = sign;
    else {  // subnormal
      exp = 127 - 15 + 1;
      while (!(mant & 0x400)) {
        mant <<= 1;
        --exp;
      }
      mant &= 0x3FF;
      bits = sign | (exp << 23) | (mant << 13);
    }
  } else if (exp == 31) {
    bits = sign | 0x7F800000 | (mant << 13);
  } else {
    bits = sign | ((exp + 127 - 15) << 23) | (mant << 13);
  }
  float f;
  std::memcpy(&f, &bits, 4);
  return f;
}

uint16_t floatToHalf(float f) {
  uint32_t bits;
  std::memcpy(&bits, &f, 4);
  const uint16_t sign = static_cast<uint16_t>((bits >> 16) & 0x8000);
  const int exp = static_cast<int>((bits >> 23) & 0xFF) - 127 + 15;
  uint32_t mant = bits & 0x7FFFFF;
  if (((bits >> 23) & 0xFF) == 0xFF) return static_cast<uint16_t>(sign | 0x7C00 | (mant ? 0x200 : 0));
  if (exp >= 31) return static_cast<uint16_t>(sign | 0x7C00);
  if (exp <= 0) {
    if (exp < -10) return sign;
    mant |= 0x800000;
    const uint32_t shift = static_cast<uint32_t>(14 - exp);
    uint32_t half = mant >> shift;
    if ((mant >> (shift - 1)) & 1) ++half;  // round half up
    return static_cast<uint16_t>(sign | half);
  }
  uint32_t half = (static_cast<uint32_t>(exp) << 10) | (mant >> 13);
  if (mant & 0x1000) ++half;  // round to nearest
  return static_cast<uint16_t>(sign | half);
}

std::string shapeText(const std::vector<size_t>& s) {
  std::string out = "[";
  for (size_t i = 0; i < s.size(); ++i) out += (i ? ", " : "") + std::to_string(s[i]);
  return out + "]";
}

}  // namespace

size_t Tensor::numel() const {
  size_t n = 1;
  for (size_t d : shape) n *= d;
  return n;
}

Result<SafeTensors> SafeTensors::read(const std::string& path) {
  std::string bytes;
  if (!readFile(path, bytes)) return makeFileError(path, "cannot be read");
  return parse(bytes, path);
}

Result<SafeTensors> SafeTensors::parse(const std::string& bytes, const std::string& name) {
  if (bytes.size() < 8) return makeFileError(name, "is not a safetensors file (shorter than its 8-byte header length)");
  uint64_t headerLen = 0;
  for (int i = 0; i < 8; ++i) headerLen |= static_cast<uint64_t>(static_cast<unsigned char>(bytes[static_cast<size_t>(i)])) << (8 * i);
  if (headerLen > bytes.size() - 8) return makeFileError(name, "is truncated: its header claims " + std::to_string(headerLen) + " bytes");
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(bytes.substr(8, headerLen));
  } catch (const std::exception& e) {
    return makeFileError(name, std::string("has an unreadable safetensors header: ") + e.what());
  }
  SafeTensors st;
  const size_t dataStart = 8 + headerLen;
  for (auto it = header.begin(); it != header.end(); ++it) {
    if (it.key() == "__metadata__") {
      for (auto m = it.value().begin(); m != it.value().end(); ++m)
        if (m.value().is_string()) st.metadata[m.key()] = m.value().get<std::string>();
      continue;
    }
    const auto& t = it.value();
    Tensor tensor;
    const std::string dtype = t.value("dtype", "");
    tensor.shape = t.value("shape", std::vector<size_t>{});
    const auto offsets = t.value("data_offsets", std::vector<size_t>{});
    const size_t width = dtype == "F32" ? 4 : dtype == "F16" ? 2 : 0;
    if (!width) return makeFileError(name, "tensor " + it.key() + " has dtype " + dtype + "; F32 or F16 is read");
    if (offsets.size() != 2 || offsets[1] < offsets[0] || dataStart + offsets[1] > bytes.size())
      return makeFileError(name, "tensor " + it.key() + " lies outside the file (truncated?)");
    if ((offsets[1] - offsets[0]) != tensor.numel() * width)
      return makeFileError(name, "tensor " + it.key() + " holds " + std::to_string(offsets[1] - offsets[0]) + " bytes for shape " + shapeText(tensor.shape));
    tensor.data.resize(tensor.numel());
    const char* src = bytes.data() + dataStart + offsets[0];
    if (width == 4) {
      std::memcpy(tensor.data.data(), src, tensor.numel() * 4);
    } else {
      for (size_t i = 0; i < tensor.numel(); ++i) {
        uint16_t h;
        std::memcpy(&h, src + 2 * i, 2);
        tensor.data[i] = halfToFloat(h);
      }
    }
    st.tensors.emplace(it.key(), std::move(tensor));
  }
  return st;
}

Status SafeTensors::write(const std::string& path, bool half) const {
  nlohmann::json header;
  header["__metadata__"] = metadata;
  size_t offset = 0;
  for (const auto& [name, t] : tensors) {
    const size_t bytes = t.numel() * (half ? 2 : 4);
    header[name] = {{"dtype", half ? "F16" : "F32"}, {"shape", t.shape}, {"data_offsets", {offset, offset + bytes}}};
    offset += bytes;
  }
  std::string text = header.dump();
  text.append((8 - text.size() % 8) % 8, ' ');
  std::string out(8, '\0');
  for (int i = 0; i < 8; ++i) out[static_cast<size_t>(i)] = static_cast<char>((text.size() >> (8 * i)) & 0xFF);
  out += text;
  for (const auto& [name, t] : tensors) {
    if (half) {
      for (float v : t.data) {
        const uint16_t h = floatToHalf(v);
        out.append(reinterpret_cast<const char*>(&h), 2);
      }
    } else {
      out.append(reinterpret_cast<const char*>(t.data.data()), t.data.size() * 4);
    }
  }
  return writeFileAtomic(path, out);
}

Result<const Tensor*> SafeTensors::get(const std::string& name, const std::vector<size_t>& shape, const std::string& file) const {
  auto it = tensors.find(name);
  if (it == tensors.end()) return makeFileError(file, "has no tensor " + name + " (another architecture?)");
  if (it->second.shape != shape)
    return makeFileError(file, "tensor " + name + " has shape " + shapeText(it->second.shape) + ", the header's architecture needs " + shapeText(shape));
  return &it->second;
}

}  // namespace ogsgg
