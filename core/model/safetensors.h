#pragma once
// safetensors files (8-byte little-endian header length, JSON header, raw little-endian data): the
// weights format the trainer writes and the Eigen engine reads. F32 and F16 tensors.

#include <map>
#include <string>
#include <vector>

#include "core/util/result.h"

namespace ogsgg {

struct Tensor {
  std::vector<size_t> shape;
  std::vector<float> data;  // C order
  size_t numel() const;
};

struct SafeTensors {
  std::map<std::string, std::string> metadata;  // "__metadata__": string values only
  std::map<std::string, Tensor> tensors;

  static Result<SafeTensors> read(const std::string& path);
  static Result<SafeTensors> parse(const std::string& bytes, const std::string& name);
  /** Writes atomically; `half` stores F16 (half the size; values rounded to 11 significant bits). */
  Status write(const std::string& path, bool half = false) const;
  /** The tensor with exactly this shape, or an error naming the file, the tensor and both shapes. */
  Result<const Tensor*> get(const std::string& name, const std::vector<size_t>& shape, const std::string& file) const;
};

}  // namespace ogsgg
