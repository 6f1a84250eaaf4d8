// Real networks through OpenCV dnn, written here: a Darknet YOLO (.cfg + .weights) and ONNX models with
// YOLOv5- and YOLOv8-style heads whose outputs are known, so every box can be checked in image pixels.

#include "core/detect/dnn_detector.h"

#include <cmath>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstring>

#include "tests/support/darknet_writer.h"
#include "tests/support/onnx_writer.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

float sigmoid(float x) { return 1 / (1 + std::exp(-x)); }

struct Files {
  std::string dir, cfg, weights, names;
};

Files darknetFiles(const std::string& name, const test::DarknetYolo& net, const std::string& names = "person\n") {
  Files f;
  f.dir = test::scratchDir(name);
  f.cfg = f.dir + "/tiny.cfg";
  f.weights = f.dir + "/tiny.weights";
  f.names = f.dir + "/tiny.names";
  test::writeFile(f.cfg, net.cfg());
  test::writeFile(f.weights, net.weights());
  test::writeFile(f.names, names);
  return f;
}

DetectorOptions optionsFor(const Files& f) {
  DetectorOptions o;
  o.model = f.cfg;
  o.weights = f.weights;
  o.names = f.names;
  return o;
}

// Anchor 0 (8 × 8) sure, anchor 1 (10 × 10, same centre) less sure and suppressed by NMS, anchor 2 unsure.
test::DarknetYolo tinyYolo() {
  test::DarknetYolo net;
  net.biases = {0, 0, 0, 0, 4, 3, /**/ 0, 0, 0, 0, 2, 3, /**/ 0, 0, 0, 0, -6, 3};
  return net;
}

TEST(DnnDetector, DarknetYoloThroughOpenCv) {
  const Files f = darknetFiles("dnn-darknet", tinyYolo());
  const DetectorOptions o = optionsFor(f);
  auto d = DnnDetector::load(o);
  ASSERT_TRUE(d) << d.error().what();
  EXPECT_EQ((*d)->head(), YoloHead::Darknet);
  EXPECT_EQ((*d)->inputWidth(), 32);  // from [net]
  // A 64 × 32 image: scale 0.5, 8 rows of padding above and below; cells centred at 4, 12, 20, 28 of the input.
  auto found = (*d)->detect(cv::Mat(32, 64, CV_8UC3, cv::Scalar(30, 60, 90)));
  ASSERT_TRUE(found) << found.error().what();
  // Anchor 0 in the grid's first and last rows lies in the padding: 4 columns x 2 rows remain, 16 x 16 pixels
  // each. Anchor 1 (20 x 20 in the image) is suppressed by them in those rows, and clipped to 2-pixel slivers
  // at the image's top and bottom edge in the others. Anchor 2 is below the threshold.
  std::set<std::pair<double, double>> corners;
  int slivers = 0;
  for (const Detection& det : *found) {
    EXPECT_EQ(det.label, 0);
    if (std::abs(det.box.h - 16) < 1e-3) {
      EXPECT_NEAR(det.confidence, sigmoid(4) * sigmoid(3), 1e-4);
      EXPECT_NEAR(det.box.w, 16, 1e-3);
      corners.insert({std::round(det.box.x), std::round(det.box.y)});
    } else {
      ++slivers;
      EXPECT_NEAR(det.confidence, sigmoid(2) * sigmoid(3), 1e-4);
      EXPECT_NEAR(det.box.h, 2, 1e-3);
      EXPECT_TRUE(std::abs(det.box.y) < 1e-3 || std::abs(det.box.y + det.box.h - 32) < 1e-3) << det.box.y;
    }
  }
  EXPECT_EQ(corners, (std::set<std::pair<double, double>>{{0, 0}, {16, 0}, {32, 0}, {48, 0}, {0, 16}, {16, 16}, {32, 16}, {48, 16}}));
  EXPECT_EQ(slivers, 8);
  EXPECT_EQ(found->size(), 16u);
  EXPECT_GT(found->front().confidence, found->back().confidence);  // most confident first
}

// A batch-normalised layer's four arrays are counted against the file too (the check of its length).
TEST(DnnDetector, BatchNormalisedLayersLoadAndTheirLengthIsChecked) {
  test::DarknetYolo net = tinyYolo();
  net.batchNorm = true;
  const Files f = darknetFiles("dnn-batchnorm", net);
  const DetectorOptions o = optionsFor(f);
  auto d = DnnDetector::load(o);
  ASSERT_TRUE(d) << d.error().what();
  auto found = (*d)->detect(cv::Mat(32, 64, CV_8UC3, cv::Scalar(30, 60, 90)));
  ASSERT_TRUE(found) << found.error().what();
  EXPECT_EQ(found->size(), 16u);
  test::writeFile(f.weights, tinyYolo().weights());  // the weights without that layer
  d = DnnDetector::load(o);
  ASSERT_FALSE(d);
  EXPECT_THAT(d.error().what(), HasSubstr("holds 72 parameters, but " + f.cfg + " needs 118"));
}

TEST(DnnDetector, OnnxHeadsOfBothLayouts) {
  // [cx, cy, w, h, objectness, class 0, class 1] in input pixels: the same proposals as the decoder test.
  const std::vector<std::vector<float>> rows = {{8, 16, 8, 8, 0.9f, 0.9f, 0.1f}, {9, 16, 8, 8, 0.8f, 0.9f, 0.1f},   {9, 16, 8, 8, 0.9f, 0.1f, 0.8f},
                                                {24, 16, 4, 4, 0.5f, 0.4f, 0.2f}, {24, 16, 16, 8, 1.0f, 0.3f, 0.6f}, {0, 0, 0, 0, 0, 0, 0}};
  const std::string dir = test::scratchDir("dnn-onnx");
  test::writeFile(dir + "/two.names", "cup\nplant\n");
  for (const bool v8 : {false, true}) {
    std::vector<float> values;
    if (!v8) {
      for (const auto& r : rows) values.insert(values.end(), r.begin(), r.end());
    } else {  // [1, 4 + C, N]: one column per proposal, class scores times the objectness
      for (int k = 0; k < 6; ++k)
        for (const auto& r : rows) values.push_back(k < 4 ? r[static_cast<size_t>(k)] : r[4] * r[static_cast<size_t>(k + 1)]);
    }
    const std::string model = dir + (v8 ? "/v8.onnx" : "/v5.onnx");
    test::writeFile(model, test::constantYoloOnnx(32, v8 ? std::vector<int64_t>{1, 6, 6} : std::vector<int64_t>{1, 6, 7}, values));
    DetectorOptions o;
    o.model = model;
    o.names = dir + "/two.names";
    o.inputWidth = o.inputHeight = 32;
    auto d = DnnDetector::load(o);
    ASSERT_TRUE(d) << d.error().what();
    auto found = (*d)->detect(cv::Mat(32, 64, CV_8UC3, cv::Scalar(200, 10, 10)));
    ASSERT_TRUE(found) << found.error().what();
    EXPECT_EQ((*d)->head(), v8 ? YoloHead::YoloV8 : YoloHead::YoloV5);
    ASSERT_EQ(found->size(), 3u) << (v8 ? "v8" : "v5");
    EXPECT_EQ((*found)[0].label, 0);
    EXPECT_NEAR((*found)[0].confidence, 0.81, 1e-5);
    EXPECT_EQ((*found)[0].box, (Box{8, 8, 16, 16}));
    EXPECT_EQ((*found)[1].label, 1);
    EXPECT_EQ((*found)[1].box, (Box{10, 8, 16, 16}));
    EXPECT_EQ((*found)[2].box, (Box{32, 8, 32, 16}));
  }
}

TEST(DnnDetector, BadFilesAreClearErrors) {
  const Files f = darknetFiles("dnn-bad", tinyYolo());
  const DetectorOptions o = optionsFor(f);
  auto expectError = [](const DetectorOptions& opts, const std::string& part) {
    auto d = DnnDetector::load(opts);
    ASSERT_FALSE(d) << part;
    EXPECT_THAT(d.error().what(), HasSubstr(part));
  };
  DetectorOptions missing = o;
  missing.weights = f.dir + "/none.weights";
  expectError(missing, f.dir + "/none.weights: no such file");
  DetectorOptions noWeights = o;
  noWeights.weights.clear();
  expectError(noWeights, "weights: a Darknet .cfg needs its .weights");
  // Two names, but the network has one class.
  test::writeFile(f.dir + "/two.names", "person\nchair\n");
  DetectorOptions names = o;
  names.names = f.dir + "/two.names";
  expectError(names, "does not have 5 + 2 columns");
  // A weights file cut short does not fit its .cfg.
  const std::string all = tinyYolo().weights();
  test::writeFile(f.dir + "/short.weights", all.substr(0, all.size() - 40));
  DetectorOptions shortWeights = o;
  shortWeights.weights = f.dir + "/short.weights";
  expectError(shortWeights, f.dir + "/short.weights: holds 62 parameters, but " + f.cfg + " needs 72");
  // A header whose version overflows major * 10 + minor in an int (the fuzz target found it: signed overflow) is
  // read as Darknet reads it (a 32-bit "seen" unless 0.2 <= version and both parts under 1000): here that leaves
  // one float too many, a clear error.
  std::string hostile = all;
  const int32_t major = -855638016;
  std::memcpy(hostile.data(), &major, sizeof major);
  test::writeFile(f.dir + "/version.weights", hostile);
  DetectorOptions version = o;
  version.weights = f.dir + "/version.weights";
  expectError(version, f.dir + "/version.weights: holds 73 parameters, but " + f.cfg + " needs 72");
  // Not an ONNX file at all.
  test::writeFile(f.dir + "/junk.onnx", "this is not a protobuf");
  DetectorOptions junk;
  junk.model = f.dir + "/junk.onnx";
  junk.names = f.names;
  expectError(junk, f.dir + "/junk.onnx");
  DetectorOptions other = o;
  other.model = f.dir + "/model.pt";
  expectError(other, "expected a Darknet .cfg or an .onnx file");
  DetectorOptions size = o;
  size.inputWidth = 33;
  expectError(size, "multiples of 32");
}

}  // namespace
}  // namespace ogsgg
