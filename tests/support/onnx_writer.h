#pragma once
// Small ONNX models written by the tests themselves (no downloaded weights): the protobuf wire format of
// ModelProto by hand, for a graph of a few nodes with float / int64 initializers.

#include <cstdint>
#include <string>
#include <vector>

namespace ogsgg::test {

struct OnnxTensor {
  std::string name;
  std::vector<int64_t> dims;
  std::vector<float> floats;   // FLOAT data, or
  std::vector<int64_t> ints;   // INT64 data
};

struct OnnxAttribute {
  std::string name;
  std::vector<int64_t> ints;  // an INTS attribute, or with `single` an INT one (its first value)
  bool single = false;
};

struct OnnxNode {
  std::string op;
  std::vector<std::string> inputs, outputs;
  std::vector<OnnxAttribute> attributes;
};

struct OnnxGraph {
  std::string input;
  std::vector<int64_t> inputDims;
  std::string output;
  std::vector<int64_t> outputDims;
  std::vector<OnnxNode> nodes;
  std::vector<OnnxTensor> initializers;
  int opset = 13;
};

/** The serialized ModelProto. */
std::string onnxModel(const OnnxGraph& graph);

/** A YOLO-shaped model on a [1, 3, side, side] input whose output is `values` whatever the image: a Conv with zero
 *  weights covering the whole input (its bias is the values), reshaped to `outputDims`. */
std::string constantYoloOnnx(int side, const std::vector<int64_t>& outputDims, const std::vector<float>& values);

}  // namespace ogsgg::test
