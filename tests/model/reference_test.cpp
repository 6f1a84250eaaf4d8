// The Eigen engine against stored LibTorch outputs (tests/data/model, written by tests/train's
// Parity.WriteStoredReferences): every architecture, box masks and image features included, in a
// build without LibTorch. With LibTorch, tests/train compares the two engines live as well.

#include <gtest/gtest.h>

#include "core/model/safetensors.h"
#include "core/model/scene_graph_model.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

class StoredReference : public ::testing::TestWithParam<std::string> {};

TEST_P(StoredReference, EigenMatchesLibTorch) {
  const std::string base = test::repoPath("tests/data/model/" + GetParam());
  auto model = SceneGraphModel::load(base + ".safetensors");
  ASSERT_TRUE(model) << model.error().what();
  auto ref = SafeTensors::read(base + "-reference.safetensors");
  ASSERT_TRUE(ref) << ref.error().what();
  const Tensor& v = ref->tensors.at("vectors");
  const Tensor& b = ref->tensors.at("boxes");
  const Tensor& expected = ref->tensors.at("scores");
  std::vector<std::vector<float>> vectors;
  std::vector<Box> boxes;
  for (size_t i = 0; i < v.shape[0]; ++i) {
    vectors.emplace_back(v.data.begin() + static_cast<long>(i * v.shape[1]), v.data.begin() + static_cast<long>((i + 1) * v.shape[1]));
    boxes.push_back({b.data[i * 4], b.data[i * 4 + 1], b.data[i * 4 + 2], b.data[i * 4 + 3]});
  }
  std::optional<FeatureMap> features;
  if (model->spec().rans()) {
    const Tensor& f = ref->tensors.at("features");
    features = FeatureMap{static_cast<int>(f.shape[0]), f.data};
  }
  for (int threads : {1, 2}) {
    const ScoreTable got = model->predict(vectors, boxes, 640, 480, features ? &*features : nullptr, {threads, {}});
    ASSERT_EQ(static_cast<size_t>(got.rows()), expected.shape[0]);
    ASSERT_EQ(static_cast<size_t>(got.predicates()), expected.shape[1]);
    float worst = 0;
    for (size_t i = 0; i < expected.data.size(); ++i) worst = std::max(worst, std::abs(got.data()[i] - expected.data[i]));
    EXPECT_LE(worst, 1e-4f) << GetParam() << ", " << threads << " threads";
  }
}

INSTANTIATE_TEST_SUITE_P(Architectures, StoredReference, ::testing::Values("simple-semantic", "simple-semantic-positional", "vrd-rans"),
                         [](const auto& info) {
                           return info.param == "simple-semantic" ? std::string("SimpleSemantic")
                                  : info.param == "vrd-rans"      ? std::string("VrdRans")
                                                                  : std::string("SemanticPositional");
                         });

}  // namespace
}  // namespace ogsgg
