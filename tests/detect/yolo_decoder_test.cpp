// The YOLO output decoders on outputs made here: both ONNX head layouts and Darknet's, the letterbox
// mapping back to image pixels, class-wise NMS, and the errors for outputs that do not fit the names.

#include "core/detect/yolo_decoder.h"

#include <random>

#include <opencv2/dnn.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

// Six proposals in the pixels of a 32 × 32 network input, two classes: [cx, cy, w, h, objectness, class 0, class 1].
const float kRows[6][7] = {
    {8, 16, 8, 8, 0.9f, 0.9f, 0.1f},    // class 0, 0.81
    {9, 16, 8, 8, 0.8f, 0.9f, 0.1f},    // class 0, 0.72, IoU 0.78 with the first: suppressed
    {9, 16, 8, 8, 0.9f, 0.1f, 0.8f},    // class 1, 0.72, same place but another class: kept
    {24, 16, 4, 4, 0.5f, 0.4f, 0.2f},   // 0.2: below the threshold
    {24, 16, 16, 8, 1.0f, 0.3f, 0.6f},  // class 1, 0.6
    {0, 0, 0, 0, 0, 0, 0}};

// A 64 × 32 image letterboxed into 32 × 32: scale 0.5, 8 rows of padding above and below.
void expectTheThreeKept(const std::vector<Detection>& d) {
  ASSERT_EQ(d.size(), 3u);
  EXPECT_EQ(d[0].label, 0);
  EXPECT_NEAR(d[0].confidence, 0.81, 1e-5);
  EXPECT_EQ(d[0].box, (Box{8, 8, 16, 16}));
  EXPECT_EQ(d[1].label, 1);
  EXPECT_NEAR(d[1].confidence, 0.72, 1e-5);
  EXPECT_EQ(d[1].box, (Box{10, 8, 16, 16}));
  EXPECT_EQ(d[2].label, 1);
  EXPECT_NEAR(d[2].confidence, 0.6, 1e-5);
  EXPECT_EQ(d[2].box, (Box{32, 8, 32, 16}));
}

TEST(Letterbox, FitsCentresAndPads) {
  const Letterbox lb = Letterbox::fit(64, 32, 32, 32);
  EXPECT_DOUBLE_EQ(lb.scale, 0.5);
  EXPECT_DOUBLE_EQ(lb.padX, 0);
  EXPECT_DOUBLE_EQ(lb.padY, 8);
  const cv::Mat out = lb.apply(cv::Mat(32, 64, CV_8UC3, cv::Scalar(0, 0, 255)));
  ASSERT_EQ(out.size(), cv::Size(32, 32));
  EXPECT_EQ(out.at<cv::Vec3b>(2, 16), cv::Vec3b(114, 114, 114));  // padding
  EXPECT_EQ(out.at<cv::Vec3b>(16, 16), cv::Vec3b(0, 0, 255));     // the image
  EXPECT_EQ(out.at<cv::Vec3b>(29, 16), cv::Vec3b(114, 114, 114));
  const Letterbox tall = Letterbox::fit(300, 600, 640, 640);
  EXPECT_DOUBLE_EQ(tall.scale, 640.0 / 600);
  EXPECT_DOUBLE_EQ(tall.padX, 160);
}

TEST(YoloDecoder, YoloV5RowsPerProposal) {
  const int dims[] = {1, 6, 7};
  cv::Mat out(3, dims, CV_32F, const_cast<float*>(&kRows[0][0]));
  auto head = yoloHeadOf({out}, 2);
  ASSERT_TRUE(head) << head.error().what();
  EXPECT_EQ(*head, YoloHead::YoloV5);
  auto d = decodeYolo({out}, 2, Letterbox::fit(64, 32, 32, 32), 64, 32, {});
  ASSERT_TRUE(d) << d.error().what();
  expectTheThreeKept(*d);
}

TEST(YoloDecoder, YoloV8ColumnsPerProposalWithoutObjectness) {
  const int dims[] = {1, 6, 6};  // 4 + 2 classes by 6 proposals
  cv::Mat out(3, dims, CV_32F);
  for (int i = 0; i < 6; ++i) {
    for (int k = 0; k < 4; ++k) out.at<float>(0, k, i) = kRows[i][k];
    for (int c = 0; c < 2; ++c) out.at<float>(0, 4 + c, i) = kRows[i][4] * kRows[i][5 + c];
  }
  // 6 × 6 fits both layouts for 2 classes only if 6 == 5 + 2: it does not, so this is YOLOv8.
  auto head = yoloHeadOf({out}, 2);
  ASSERT_TRUE(head) << head.error().what();
  EXPECT_EQ(*head, YoloHead::YoloV8);
  auto d = decodeYolo({out}, 2, Letterbox::fit(64, 32, 32, 32), 64, 32, {});
  ASSERT_TRUE(d) << d.error().what();
  expectTheThreeKept(*d);
}

TEST(YoloDecoder, DarknetRowsAreFractionsOfTheInputPerScale) {
  // Two scales; OpenCV's region layer has already multiplied class scores by the objectness.
  cv::Mat a(3, 7, CV_32F, cv::Scalar(0)), b(3, 7, CV_32F, cv::Scalar(0));
  for (int i = 0; i < 3; ++i) {
    cv::Mat& m = i < 2 ? a : b;
    const int r = i < 2 ? i : 0;
    const int src[] = {0, 2, 4};
    const float* row = kRows[src[i]];
    for (int k = 0; k < 4; ++k) m.at<float>(r, k) = row[k] / 32;
    m.at<float>(r, 4) = row[4];
    for (int c = 0; c < 2; ++c) m.at<float>(r, 5 + c) = row[4] * row[5 + c];
  }
  auto d = decodeYolo({a, b}, 2, Letterbox::fit(64, 32, 32, 32), 64, 32, {});
  ASSERT_TRUE(d) << d.error().what();
  expectTheThreeKept(*d);
}

TEST(YoloDecoder, BoxesAreClippedAndEmptyOnesDropped) {
  const float rows[2][6] = {{2, 16, 8, 8, 1, 1}, {16, 2, 8, 2, 1, 1}};  // half outside on the left; wholly in the top padding
  const int dims[] = {1, 2, 6};
  cv::Mat out(3, dims, CV_32F, const_cast<float*>(&rows[0][0]));
  auto d = decodeYolo({out}, 1, Letterbox::fit(64, 32, 32, 32), 64, 32, {});
  ASSERT_TRUE(d) << d.error().what();
  ASSERT_EQ(d->size(), 1u);
  EXPECT_EQ(d->front().box, (Box{0, 8, 12, 16}));
}

TEST(YoloDecoder, ThresholdsAndTheCap) {
  const int dims[] = {1, 6, 7};
  cv::Mat out(3, dims, CV_32F, const_cast<float*>(&kRows[0][0]));
  DecodeOptions o;
  o.confidence = 0.7f;
  auto d = decodeYolo({out}, 2, Letterbox::fit(64, 32, 32, 32), 64, 32, o);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->size(), 2u);
  o.confidence = 0.1f;
  o.nms = 1.0f;  // nothing suppressed
  d = decodeYolo({out}, 2, Letterbox::fit(64, 32, 32, 32), 64, 32, o);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->size(), 5u);
  o.maxDetections = 2;
  d = decodeYolo({out}, 2, Letterbox::fit(64, 32, 32, 32), 64, 32, o);
  ASSERT_TRUE(d);
  ASSERT_EQ(d->size(), 2u);
  EXPECT_GE((*d)[0].confidence, (*d)[1].confidence);
}

// Our bounded NMS keeps what OpenCV's NMSBoxes per class keeps (then the most confident maxDetections), on
// random crowded scenes of three classes; and a crowd of 200,000 candidates is cut at maxDetections (issue 28:
// NMSBoxes took minutes on the candidates of an 8192 × 8192 input).
TEST(YoloDecoder, BoundedNmsKeepsWhatNmsBoxesKeeps) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> at(0, 200), size(4, 60), conf(0.05f, 1.0f);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Detection> found;
    for (int i = 0; i < 300; ++i) found.push_back({static_cast<int>(rng() % 3), conf(rng), {at(rng), at(rng), size(rng), size(rng)}});
    for (int cap : {0, 25}) {
      const std::vector<Detection> ours = suppressPerClass(found, 0.45f, cap);
      std::vector<Detection> want;
      for (int label = 0; label < 3; ++label) {
        std::vector<cv::Rect2d> boxes;
        std::vector<float> scores;
        std::vector<size_t> members;
        for (size_t i = 0; i < found.size(); ++i)
          if (found[i].label == label) {
            boxes.emplace_back(found[i].box.x, found[i].box.y, found[i].box.w, found[i].box.h);
            scores.push_back(found[i].confidence);
            members.push_back(i);
          }
        std::vector<int> indices;
        cv::dnn::NMSBoxes(boxes, scores, 0.0f, 0.45f, indices);
        for (int k : indices) want.push_back(found[members[static_cast<size_t>(k)]]);
      }
      std::stable_sort(want.begin(), want.end(), [](const Detection& a, const Detection& b) { return a.confidence > b.confidence; });
      if (cap > 0 && want.size() > static_cast<size_t>(cap)) want.resize(static_cast<size_t>(cap));
      ASSERT_EQ(ours.size(), want.size()) << "trial " << trial << ", cap " << cap;
      for (size_t i = 0; i < ours.size(); ++i) {
        EXPECT_EQ(ours[i].label, want[i].label);
        EXPECT_EQ(ours[i].box, want[i].box);
      }
    }
  }
  std::vector<Detection> crowd;
  for (int i = 0; i < 200000; ++i) crowd.push_back({0, 0.3f + 0.5f * static_cast<float>(i % 1000) / 1000, {static_cast<double>((i % 450) * 18), static_cast<double>((i / 450) * 18), 16, 16}});
  EXPECT_EQ(suppressPerClass(crowd, 0.45f, 300).size(), 300u);
}

TEST(YoloDecoder, OutputsThatDoNotFitTheNamesAreErrors) {
  const int dims[] = {1, 6, 7};
  cv::Mat v5(3, dims, CV_32F, cv::Scalar(0));
  auto r = yoloHeadOf({v5}, 80);
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error().what(), HasSubstr("[1, 6, 7] is neither YOLOv5-style [1, N, 85] nor YOLOv8-style [1, 84, N] for 80 class names"));
  cv::Mat darknet(4, 10, CV_32F, cv::Scalar(0));
  r = yoloHeadOf({darknet}, 2);
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error().what(), HasSubstr("does not have 5 + 2 columns"));
  EXPECT_FALSE(yoloHeadOf({}, 2));
  // Not a number is never a proposal.
  const float nan[1][7] = {{NAN, 16, 8, 8, 1, 1, 0}};
  const int one[] = {1, 1, 7};
  auto d = decodeYolo({cv::Mat(3, one, CV_32F, const_cast<float*>(&nan[0][0]))}, 2, Letterbox::fit(32, 32, 32, 32), 32, 32, {});
  ASSERT_TRUE(d);
  EXPECT_TRUE(d->empty());
}

}  // namespace
}  // namespace ogsgg
