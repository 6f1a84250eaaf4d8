// ONNX models that crashed OpenCV's importer or made it read past its buffers (issue 28): each is refused by
// our walk of the protobuf first, naming the file and what is wrong; the tests' own models pass.

#include "core/detect/onnx_check.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/detect/dnn_detector.h"
#include "tests/support/darknet_writer.h"
#include "tests/support/onnx_writer.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

// The tests' constant YOLO head with its Conv changed.
test::OnnxGraph yolo() {
  test::OnnxGraph g;
  g.input = "images";
  g.inputDims = {1, 3, 32, 32};
  g.output = "output";
  g.outputDims = {1, 1, 6};
  g.initializers.push_back({"W", {6, 3, 32, 32}, std::vector<float>(6 * 3 * 32 * 32, 0.0f), {}});
  g.initializers.push_back({"B", {6}, std::vector<float>(6, 0.5f), {}});
  g.initializers.push_back({"shape", {3}, {}, {1, 1, 6}});
  g.nodes.push_back({"Conv", {"images", "W", "B"}, {"conv"}, {{"kernel_shape", {32, 32}}}});
  g.nodes.push_back({"Reshape", {"conv", "shape"}, {"output"}, {}});
  return g;
}

void expectRefused(const std::string& name, const std::string& model, const std::string& expected) {
  const Status st = checkOnnxModel("m.onnx", model);
  ASSERT_FALSE(st) << name;
  EXPECT_THAT(st.error().what(), HasSubstr(expected)) << name;
  const std::string dir = test::scratchDir("onnx-bad-" + name);
  test::writeFile(dir + "/m.onnx", model);
  test::writeFile(dir + "/m.names", "person\n");
  DetectorOptions o;
  o.model = dir + "/m.onnx";
  o.names = dir + "/m.names";
  auto d = DnnDetector::load(o);
  ASSERT_FALSE(d) << name;
  EXPECT_THAT(d.error().what(), HasSubstr(dir + "/m.onnx: "));
  EXPECT_THAT(d.error().what(), HasSubstr(expected));
}

TEST(OnnxCheck, TheTestsModelsPass) {
  const Status a = checkOnnxModel("yolo.onnx", test::onnxModel(yolo()));
  EXPECT_TRUE(a) << (a ? "" : a.error().what());
  const Status b = checkOnnxModel("v8.onnx", test::constantYoloOnnx(32, {1, 6, 4}, std::vector<float>(24, 0.1f)));
  EXPECT_TRUE(b) << (b ? "" : b.error().what());
}

TEST(OnnxCheck, HostileModelsAreRefused) {
  for (int64_t group : {0, -1, 1000000}) {
    test::OnnxGraph g = yolo();
    g.nodes[0].attributes.push_back({"group", {group}, true});
    expectRefused("group" + std::to_string(group), test::onnxModel(g), "(Conv) group=" + std::to_string(group) + ": must be from 1 to 65536");
  }
  {
    test::OnnxGraph g = yolo();
    g.nodes[0].attributes.push_back({"strides", {0, 1}});
    expectRefused("strides", test::onnxModel(g), "strides=0: must be from 1");
  }
  {
    test::OnnxGraph g = yolo();
    g.initializers[1].dims = {1000};  // 6 floats of data
    expectRefused("dims-past-data", test::onnxModel(g), "initializer \"B\": dims [1000] claim 1000 elements (4000 bytes), but its data holds 24 bytes");
  }
  {
    test::OnnxGraph g = yolo();
    g.initializers[1].dims = {(int64_t{1} << 32) + 6};  // wraps to 6 in 32 bits
    expectRefused("dim-wraps", test::onnxModel(g), "dim 4294967302 is out of range");
  }
  {
    test::OnnxGraph g = yolo();
    g.initializers[0].dims = {1 << 30, 1 << 30, 1 << 30};
    expectRefused("dims-overflow", test::onnxModel(g), "claim more than 2^40 elements");
  }
  const std::string good = test::onnxModel(yolo());
  expectRefused("truncated", good.substr(0, good.size() / 2), "the protobuf is broken");
  expectRefused("not-protobuf", "this is not a protobuf at all", "m.onnx");
}

}  // namespace
}  // namespace ogsgg
