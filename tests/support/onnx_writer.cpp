#include "tests/support/onnx_writer.h"

#include <cstring>

namespace ogsgg::test {
namespace {

void varint(std::string& out, uint64_t v) {
  while (v >= 0x80) {
    out += static_cast<char>((v & 0x7f) | 0x80);
    v >>= 7;
  }
  out += static_cast<char>(v);
}
void key(std::string& out, int field, int wire) { varint(out, static_cast<uint64_t>(field) << 3 | static_cast<uint64_t>(wire)); }
void intField(std::string& out, int field, int64_t v) {
  key(out, field, 0);
  varint(out, static_cast<uint64_t>(v));
}
void bytesField(std::string& out, int field, const std::string& bytes) {
  key(out, field, 2);
  varint(out, bytes.size());
  out += bytes;
}

std::string tensorType(const std::vector<int64_t>& dims) {
  std::string shape;
  for (int64_t d : dims) {
    std::string dim;
    intField(dim, 1, d);  // dim_value
    bytesField(shape, 1, dim);
  }
  std::string tensor;
  intField(tensor, 1, 1);  // elem_type FLOAT
  bytesField(tensor, 2, shape);
  std::string type;
  bytesField(type, 1, tensor);
  return type;
}

std::string valueInfo(const std::string& name, const std::vector<int64_t>& dims) {
  std::string v;
  bytesField(v, 1, name);
  bytesField(v, 2, tensorType(dims));
  return v;
}

std::string tensor(const OnnxTensor& t) {
  std::string out;
  for (int64_t d : t.dims) intField(out, 1, d);
  intField(out, 2, t.ints.empty() ? 1 : 7);  // FLOAT or INT64
  bytesField(out, 8, t.name);
  std::string raw(t.ints.empty() ? t.floats.size() * 4 : t.ints.size() * 8, '\0');  // little-endian, as this machine
  if (t.ints.empty()) std::memcpy(raw.data(), t.floats.data(), raw.size());
  else std::memcpy(raw.data(), t.ints.data(), raw.size());
  bytesField(out, 9, raw);
  return out;
}

std::string node(const OnnxNode& n, int index) {
  std::string out;
  for (const std::string& i : n.inputs) bytesField(out, 1, i);
  for (const std::string& o : n.outputs) bytesField(out, 2, o);
  bytesField(out, 3, n.op + std::to_string(index));
  bytesField(out, 4, n.op);
  for (const OnnxAttribute& a : n.attributes) {
    std::string attr;
    bytesField(attr, 1, a.name);
    if (a.single) {
      intField(attr, 3, a.ints.at(0));
      intField(attr, 20, 2);  // INT
    } else {
      for (int64_t v : a.ints) intField(attr, 8, v);
      intField(attr, 20, 7);  // INTS
    }
    bytesField(out, 5, attr);
  }
  return out;
}

}  // namespace

std::string onnxModel(const OnnxGraph& g) {
  std::string graph;
  for (size_t i = 0; i < g.nodes.size(); ++i) bytesField(graph, 1, node(g.nodes[i], static_cast<int>(i)));
  bytesField(graph, 2, "test");
  for (const OnnxTensor& t : g.initializers) bytesField(graph, 5, tensor(t));
  bytesField(graph, 11, valueInfo(g.input, g.inputDims));
  bytesField(graph, 12, valueInfo(g.output, g.outputDims));
  std::string model;
  intField(model, 1, 7);  // ir_version
  bytesField(model, 2, "ogsgg-tests");
  bytesField(model, 7, graph);
  std::string opset;
  bytesField(opset, 1, "");
  intField(opset, 2, g.opset);
  bytesField(model, 8, opset);
  return model;
}

std::string constantYoloOnnx(int side, const std::vector<int64_t>& outputDims, const std::vector<float>& values) {
  const int64_t filters = static_cast<int64_t>(values.size());
  OnnxGraph g;
  g.input = "images";
  g.inputDims = {1, 3, side, side};
  g.output = "output";
  g.outputDims = outputDims;
  g.initializers.push_back({"W", {filters, 3, side, side}, std::vector<float>(static_cast<size_t>(filters * 3 * side * side), 0.0f), {}});
  g.initializers.push_back({"B", {filters}, values, {}});
  g.initializers.push_back({"shape", {static_cast<int64_t>(outputDims.size())}, {}, outputDims});
  g.nodes.push_back({"Conv", {"images", "W", "B"}, {"conv"}, {{"kernel_shape", {side, side}}}});
  g.nodes.push_back({"Reshape", {"conv", "shape"}, {"output"}, {}});
  return onnxModel(g);
}

}  // namespace ogsgg::test
