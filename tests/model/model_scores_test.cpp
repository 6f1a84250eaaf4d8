// A model's scores for a whole dataset: one table per image, columns named by the model; a progress
// callback that says stop makes it a cancelled error, never a partial "success".

#include "core/model/model_scores.h"

#include <gtest/gtest.h>

#include "core/scene/formats/dataset_format.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

struct Fixture {
  SceneGraphModel model = SceneGraphModel::load(test::repoPath("resources/models/embedded.safetensors")).value();
  SemanticVectors vectors = SemanticVectors::load(test::repoPath("resources/vectors/wordnet-250.vec")).value();
  Dataset test = readDataset(test::repoPath("sample_data/teresa-like/teresa-like.json")).value();
};

TEST(PredictDataset, OneTablePerImage) {
  Fixture f;
  auto scores = predictDataset(f.model, f.test, f.vectors);
  ASSERT_TRUE(scores) << scores.error().what();
  EXPECT_EQ(scores->predicates, f.model.spec().predicates);
  ASSERT_EQ(scores->images.size(), f.test.images.size());
  for (const SceneGraph& g : f.test.images) {
    const ScoreTable& t = scores->images.at(g.id);
    EXPECT_EQ(t.objects(), static_cast<int>(g.objects.size())) << g.id;
    EXPECT_EQ(t.predicates(), static_cast<int>(f.model.spec().predicates.size())) << g.id;
  }
}

TEST(PredictDataset, AProgressCallbackThatSaysStopCancels) {
  Fixture f;
  size_t calls = 0;
  PredictOptions o;
  o.run = {2, [&](size_t, size_t) { return ++calls < 2; }};
  auto scores = predictDataset(f.model, f.test, f.vectors, o);
  ASSERT_FALSE(scores);
  EXPECT_TRUE(scores.error().cancelled);
  EXPECT_EQ(scores.error().what(), "prediction cancelled");
  EXPECT_GE(calls, 2u);
  // Without a stop, the same options finish.
  o.run.progress = [](size_t, size_t) { return true; };
  EXPECT_TRUE(predictDataset(f.model, f.test, f.vectors, o));
}

}  // namespace
}  // namespace ogsgg
