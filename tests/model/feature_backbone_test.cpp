// Image feature maps for VRD-RANS: the builtin backbone, an OpenCV dnn network (a small Darknet
// network written here), and images that cannot be read.

#include "core/model/feature_backbone.h"

#include <cmath>
#include <cstdint>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <opencv2/imgcodecs.hpp>

#include "core/scene/image_files.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

const std::string kImages = test::repoPath("sample_data/teresa-like/images");

TEST(BuiltinBackbone, DeterministicFiniteAndImageDependent) {
  auto backbone = builtinBackbone();
  auto a = backbone->featuresOfFile(kImages + "/1.png");
  auto again = backbone->featuresOfFile(kImages + "/1.png");
  auto b = backbone->featuresOfFile(kImages + "/2.png");
  ASSERT_TRUE(a && again && b) << (a ? "" : a.error().what());
  EXPECT_EQ(a->channels, 32);
  ASSERT_EQ(a->data.size(), 32u * 100u);
  EXPECT_EQ(a->data, again->data);
  double diff = 0;
  for (size_t i = 0; i < a->data.size(); ++i) {
    ASSERT_TRUE(std::isfinite(a->data[i]));
    EXPECT_GE(a->data[i], -0.01f);
    EXPECT_LE(a->data[i], 2.f);
    diff += std::abs(a->data[i] - b->data[i]);
  }
  EXPECT_GT(diff, 1.0) << "two different robot images gave nearly the same features";
}

TEST(BuiltinBackbone, UniformImageHasNoEdgesAndItsColour) {
  const cv::Mat grey(120, 160, CV_8UC3, cv::Scalar(128, 128, 128));
  auto f = builtinBackbone()->features(grey);
  ASSERT_TRUE(f);
  for (int cell = 0; cell < kFeatureCells; ++cell) {
    EXPECT_NEAR(f->data[static_cast<size_t>(cell)], 137.0 / 255.0, 0.01);  // L of mid grey in OpenCV's 8-bit Lab
    for (int c = 6; c < 16; ++c) EXPECT_FLOAT_EQ(f->data[static_cast<size_t>(c * kFeatureCells + cell)], 0.f) << "channel " << c;
  }
  // A vertical edge down the middle shows in the cells beside it and not in the corners.
  cv::Mat split = grey.clone();
  split.colRange(80, 160).setTo(cv::Scalar(20, 20, 20));
  auto e = builtinBackbone()->features(split);
  ASSERT_TRUE(e);
  EXPECT_GT(e->data[14 * kFeatureCells + 5 * 10 + 4] + e->data[14 * kFeatureCells + 5 * 10 + 5], 0.01f);
  EXPECT_FLOAT_EQ(e->data[14 * kFeatureCells + 0], 0.f);
}

// A Darknet network of one 1×1 linear convolution: each output channel is b + w·(R, G, B)/255.
void writeDarknet(const std::string& dir, const std::vector<float>& bias, const std::vector<float>& weights) {
  std::ofstream(dir + "/tiny.cfg") << "[net]\nwidth=40\nheight=40\nchannels=3\n\n"
                                      "[convolutional]\nbatch_normalize=0\nfilters=" << bias.size()
                                   << "\nsize=1\nstride=1\npad=0\nactivation=linear\n";
  std::ofstream out(dir + "/tiny.weights", std::ios::binary);
  const int32_t version[3] = {0, 2, 0};
  const uint64_t seen = 0;
  out.write(reinterpret_cast<const char*>(version), sizeof version);
  out.write(reinterpret_cast<const char*>(&seen), sizeof seen);
  out.write(reinterpret_cast<const char*>(bias.data()), static_cast<std::streamsize>(bias.size() * sizeof(float)));
  out.write(reinterpret_cast<const char*>(weights.data()), static_cast<std::streamsize>(weights.size() * sizeof(float)));
}

TEST(DnnBackbone, TapsADarknetLayerAndPoolsIt) {
  const std::string dir = test::scratchDir("dnn");
  const std::vector<float> bias{0.5f, -1.f}, weights{1.f, 0.f, 0.f, 0.f, 2.f, -1.f};  // [2 filters × (R, G, B)]
  writeDarknet(dir, bias, weights);
  BackboneSpec spec;
  spec.kind = "opencv-dnn";
  spec.model = dir + "/tiny.cfg";
  spec.weights = dir + "/tiny.weights";
  spec.layer = "conv_0";
  spec.inputSize = 40;
  spec.channels = 2;
  auto backbone = makeBackbone(spec);
  ASSERT_TRUE(backbone) << backbone.error().what();
  const cv::Mat image(60, 80, CV_8UC3, cv::Scalar(51, 102, 204));  // B, G, R
  auto f = (*backbone)->features(image);
  ASSERT_TRUE(f) << f.error().what();
  ASSERT_EQ(f->channels, 2);
  const float r = 204 / 255.f, g = 102 / 255.f, b = 51 / 255.f;
  for (int cell = 0; cell < kFeatureCells; ++cell) {
    EXPECT_NEAR(f->data[static_cast<size_t>(cell)], 0.5f + r, 1e-4);
    EXPECT_NEAR(f->data[static_cast<size_t>(kFeatureCells + cell)], -1.f + 2 * g - b, 1e-4);
  }
  // The model's channel count must be the layer's; a layer that is not there lists the real ones.
  spec.channels = 512;
  auto wrong = makeBackbone(spec);
  ASSERT_TRUE(wrong);
  EXPECT_THAT((*wrong)->features(image).error().message, HasSubstr("has 2 channels; the model expects 512"));
  spec.layer = "conv_7";
  auto missing = makeBackbone(spec);
  ASSERT_FALSE(missing);
  EXPECT_THAT(missing.error().what(), HasSubstr("has no layer \"conv_7\" (its layers: conv_0"));
  spec.weights = dir + "/absent.weights";
  EXPECT_THAT(makeBackbone(spec).error().what(), HasSubstr("absent.weights: does not exist"));
}

TEST(Images, UnreadableFilesAreClearErrors) {
  const std::string dir = test::scratchDir("images-bad");
  std::ofstream(dir + "/7.png") << "\x89PNG\r\n\x1a\n but then nothing an image would hold";
  auto bad = builtinBackbone()->featuresOfFile(dir + "/7.png");
  ASSERT_FALSE(bad);
  EXPECT_THAT(bad.error().what(), HasSubstr("7.png: cannot be read as an image"));
  EXPECT_THAT(readImage(dir + "/8.png").error().what(), HasSubstr("8.png: does not exist"));
  auto found = findImage(dir, "7");
  ASSERT_TRUE(found);
  EXPECT_EQ(*found, dir + "/7.png");
  EXPECT_THAT(findImage(dir, "9").error().what(), HasSubstr("has no image file for image 9 (tried 9 with no extension and with .png, .jpg"));
}

}  // namespace
}  // namespace ogsgg
