// core/model without LibTorch: the shipped embedded model's safetensors written back (F32 and F16) and
// read again predict the same scores (F16 rounds what it cannot hold), and broken files are clear errors naming what is wrong.

#include "core/model/safetensors.h"

#include <filesystem>
#include <fstream>
#include <iterator>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/model/scene_graph_model.h"
#include "core/model/semantic_vectors.h"
#include "core/scene/formats/dataset_format.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kEmbedded = test::repoPath("resources/models/embedded.safetensors");

ScoreTable scoresOnImage19(const SceneGraphModel& model) {
  auto vectors = SemanticVectors::load(test::repoPath("resources/vectors/wordnet-250.vec"));
  auto ds = readDataset(test::repoPath("sample_data/teresa-like/teresa-like.json"));
  EXPECT_TRUE(vectors && ds);
  for (const SceneGraph& g : ds->images)
    if (g.id == "19") {
      auto v = classVectors(g, ds->classes.names(), *vectors);
      EXPECT_TRUE(v);
      std::vector<Box> boxes;
      for (const SceneObject& o : g.objects) boxes.push_back(o.box);
      return model.predict(*v, boxes, g.width, g.height);
    }
  ADD_FAILURE() << "no image 19";
  return {};
}

TEST(Safetensors, TheEmbeddedModelRoundTripsInFullAndHalfPrecision) {
  auto w = SafeTensors::read(kEmbedded);
  ASSERT_TRUE(w) << w.error().what();
  const std::string dir = test::scratchDir("safetensors");
  ASSERT_TRUE(w->write(dir + "/full.safetensors"));
  ASSERT_TRUE(w->write(dir + "/half.safetensors", true));
  EXPECT_LT(fs::file_size(dir + "/half.safetensors"), fs::file_size(dir + "/full.safetensors") * 6 / 10);
  auto original = SceneGraphModel::load(kEmbedded), full = SceneGraphModel::load(dir + "/full.safetensors"),
       half = SceneGraphModel::load(dir + "/half.safetensors");
  ASSERT_TRUE(original && full && half);
  const ScoreTable a = scoresOnImage19(*original), b = scoresOnImage19(*full), c = scoresOnImage19(*half);
  ASSERT_GT(a.rows(), 100);
  ASSERT_EQ(a.data().size(), b.data().size());
  ASSERT_EQ(a.data().size(), c.data().size());
  double worstHalf = 0;
  for (size_t i = 0; i < a.data().size(); ++i) {
    EXPECT_EQ(a.data()[i], b.data()[i]) << i;  // F32 written back is bit for bit the same model
    worstHalf = std::max(worstHalf, static_cast<double>(std::abs(a.data()[i] - c.data()[i])));
  }
  EXPECT_EQ(worstHalf, 0.0);  // the shipped weights are F16 already: writing them as F16 loses nothing
  // A value F16 cannot hold is rounded to 11 significant bits, and F32 keeps it.
  w->tensors.begin()->second.data[0] = 1.0f / 3.0f;
  ASSERT_TRUE(w->write(dir + "/third-half.safetensors", true));
  ASSERT_TRUE(w->write(dir + "/third-full.safetensors"));
  auto h = SafeTensors::read(dir + "/third-half.safetensors"), f = SafeTensors::read(dir + "/third-full.safetensors");
  ASSERT_TRUE(h && f);
  const float rounded = h->tensors.begin()->second.data[0];
  EXPECT_NE(rounded, 1.0f / 3.0f);
  EXPECT_NEAR(rounded, 1.0f / 3.0f, 1.0 / 3.0 / 1024);
  EXPECT_EQ(f->tensors.begin()->second.data[0], 1.0f / 3.0f);
}

TEST(Safetensors, BrokenFilesAreClearErrors) {
  const std::string dir = test::scratchDir("safetensors-bad");
  std::string bytes;
  {
    std::ifstream in(kEmbedded, std::ios::binary);
    bytes.assign(std::istreambuf_iterator<char>(in), {});
  }
  std::ofstream(dir + "/truncated.safetensors", std::ios::binary) << bytes.substr(0, bytes.size() - 100);
  auto t = SceneGraphModel::load(dir + "/truncated.safetensors");
  ASSERT_FALSE(t);
  EXPECT_THAT(t.error().what(), HasSubstr("truncated.safetensors"));
  EXPECT_THAT(t.error().what(), HasSubstr("lies outside the file (truncated?)"));
  auto w = SafeTensors::read(kEmbedded);
  ASSERT_TRUE(w);
  w->metadata.clear();
  ASSERT_TRUE(w->write(dir + "/plain.safetensors"));
  EXPECT_THAT(SceneGraphModel::load(dir + "/plain.safetensors").error().message, HasSubstr("has no OG-SGG model header"));
  auto one = SafeTensors::read(kEmbedded);
  ASSERT_TRUE(one);
  one->tensors.erase(one->tensors.begin());
  ASSERT_TRUE(one->write(dir + "/missing.safetensors"));
  auto m = SceneGraphModel::load(dir + "/missing.safetensors");
  ASSERT_FALSE(m);
  EXPECT_THAT(m.error().what(), HasSubstr("has no tensor"));
}

}  // namespace
}  // namespace ogsgg
