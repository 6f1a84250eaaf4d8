#include "core/model/safetensors.h"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>

#include <nlohmann/json.hpp>

#include "core/util/atomic_file.h"
#include "core/util/json_document.h"
#include "core/util/text.h"

namespace ogsgg {
namespace {

constexpr uint64_t kMaxHeaderBytes = 100'000'000;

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
  if (std::string why = fileProblem(path); !why.empty()) return makeFileError(path, why);
  // The header first: a file whose header is not a safetensors header is refused before its data
  // (which may be gigabytes, or a sparse file of zeros) is read.
  const std::string lead = readHead(path, 8);
  if (lead.size() == 8) {
    uint64_t headerLen = 0;
    for (int i = 0; i < 8; ++i) headerLen |= static_cast<uint64_t>(static_cast<unsigned char>(lead[static_cast<size_t>(i)])) << (8 * i);
    std::error_code ec;
    const uint64_t size = std::filesystem::file_size(path, ec);
    if (!ec && headerLen > size - 8) return makeFileError(path, "is truncated: its header claims " + std::to_string(headerLen) + " bytes");
    if (!ec && headerLen <= kMaxHeaderBytes) {
      const std::string head = readHead(path, static_cast<size_t>(8 + headerLen));
      if (head.size() == 8 + headerLen) {
        // An unreadable header fails here exactly as it would after the whole file was read.
        if (!parseJsonDocument(std::string_view(head).substr(8), path)) return parse(head, path).error();
      }
    } else if (!ec && headerLen > kMaxHeaderBytes) {
      return makeFileError(path, "claims a safetensors header of " + std::to_string(headerLen) + " bytes (more than 100 MB): not a weights file");
    }
  }
  std::string bytes;
  if (!readFile(path, bytes)) return makeFileError(path, readProblem(path));
  return parse(bytes, path);
}

namespace {

// Non-negative integers of a JSON array, or nothing (wrong type, negative, fraction, too large).
std::optional<std::vector<uint64_t>> unsignedList(const nlohmann::json& j) {
  if (!j.is_array()) return std::nullopt;
  std::vector<uint64_t> out;
  for (const auto& v : j) {
    if (!v.is_number_unsigned()) return std::nullopt;
    out.push_back(v.get<uint64_t>());
  }
  return out;
}

}  // namespace

Result<SafeTensors> SafeTensors::parse(const std::string& bytes, const std::string& name) {
  if (bytes.size() < 8) return makeFileError(name, "is not a safetensors file (shorter than its 8-byte header length)");
  uint64_t headerLen = 0;
  for (int i = 0; i < 8; ++i) headerLen |= static_cast<uint64_t>(static_cast<unsigned char>(bytes[static_cast<size_t>(i)])) << (8 * i);
  if (headerLen > bytes.size() - 8) return makeFileError(name, "is truncated: its header claims " + std::to_string(headerLen) + " bytes");
  nlohmann::json header;
  try {
    header = nlohmann::json::parse(bytes.substr(8, headerLen));
  } catch (const nlohmann::json::parse_error& e) {
    return makeFileError(name, "has a safetensors header that is not valid JSON (at byte " + std::to_string(8 + e.byte) + ")");
  } catch (const std::exception&) {
    return makeFileError(name, "has a safetensors header with a number out of range");
  }
  if (!header.is_object()) return makeFileError(name, "has a safetensors header that is not a JSON object");
  SafeTensors st;
  const uint64_t dataStart = 8 + headerLen, dataSize = bytes.size() - dataStart;
  for (auto it = header.begin(); it != header.end(); ++it) {
    const std::string key = printable(it.key());
    if (it.key() == "__metadata__") {
      if (!it.value().is_object()) return makeFileError(name, "has a __metadata__ entry that is not an object");
      for (auto m = it.value().begin(); m != it.value().end(); ++m)
        if (m.value().is_string()) st.metadata[m.key()] = m.value().get<std::string>();
      continue;
    }
    const auto& t = it.value();
    if (!t.is_object()) return makeFileError(name, "tensor " + key + " is not a JSON object with dtype, shape and data_offsets");
    const std::string dtype = t.contains("dtype") && t["dtype"].is_string() ? t["dtype"].get<std::string>() : std::string();
    const size_t width = dtype == "F32" ? 4 : dtype == "F16" ? 2 : 0;
    if (!width) return makeFileError(name, "tensor " + key + " has dtype \"" + printable(dtype) + "\"; F32 or F16 is read");
    const auto shape = t.contains("shape") ? unsignedList(t["shape"]) : std::nullopt;
    if (!shape) return makeFileError(name, "tensor " + key + " has no shape of non-negative integers");
    const auto offsets = t.contains("data_offsets") ? unsignedList(t["data_offsets"]) : std::nullopt;
    if (!offsets || offsets->size() != 2) return makeFileError(name, "tensor " + key + " has no data_offsets [begin, end]");
    const uint64_t begin = (*offsets)[0], end = (*offsets)[1];
    if (end < begin || end > dataSize) return makeFileError(name, "tensor " + key + " lies outside the file (truncated?)");
    // The element count; a product that overflows is refused, never wrapped.
    uint64_t numel = 1, need = 0;
    bool overflow = false;
    for (uint64_t d : *shape) overflow = overflow || __builtin_mul_overflow(numel, d, &numel);
    overflow = overflow || __builtin_mul_overflow(numel, static_cast<uint64_t>(width), &need);
    if (overflow || need != end - begin)
      return makeFileError(name, "tensor " + key + " holds " + std::to_string(end - begin) + " bytes, which its shape " +
                                     shapeText(std::vector<size_t>(shape->begin(), shape->end())) + " of " + dtype + " does not fit");
    Tensor tensor;
    tensor.shape.assign(shape->begin(), shape->end());
    tensor.data.resize(numel);
    const char* src = bytes.data() + dataStart + begin;
    if (width == 4) {
      std::memcpy(tensor.data.data(), src, numel * 4);
    } else {
      for (size_t i = 0; i < numel; ++i) {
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
