// A model's scores for a whole dataset: one table per image, columns named by the model; a progress
// callback that says stop makes it a cancelled error, never a partial "success".

#include "core/model/model_scores.h"

#include <gtest/gtest.h>

#include <algorithm>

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

// An image of n random boxes of the dataset's first classes.
SceneGraph manyObjects(const std::string& id, int n, int classes) {
  SceneGraph g;
  g.id = id;
  g.width = g.height = 1000;
  for (int i = 0; i < n; ++i) g.objects.push_back({i % classes, {static_cast<double>(i * 37 % 900), static_cast<double>(i * 53 % 900), 40, 60}, {}});
  return g;
}

TEST(PredictDataset, AnImageAboveTheObjectLimitIsAnErrorBeforeAnyWork) {
  Fixture f;
  f.test.images.push_back(manyObjects("crowded", 30, f.test.classes.size()));
  PredictOptions o;
  o.maxObjects = 29;
  bool called = false;
  o.run.progress = [&](size_t, size_t) { return called = true; };
  auto scores = predictDataset(f.model, f.test, f.vectors, o);
  ASSERT_FALSE(scores);
  EXPECT_EQ(scores.error().what(), "image crowded has 30 objects, 870 pairs to score: more than the limit of 29 objects (812 pairs); raise the limit to score it");
  EXPECT_FALSE(called);
  o.maxObjects = 0;  // no limit
  EXPECT_TRUE(predictDataset(f.model, f.test, f.vectors, o));
}

TEST(PredictDataset, ALargeImageRunsOnEveryThreadWithProgressInPairs) {
  Fixture f;
  // One image with most of the pairs: scored alone on both threads; the tables equal a one-thread run's.
  f.test.images.push_back(manyObjects("large", 120, f.test.classes.size()));
  size_t total = 0;
  for (const SceneGraph& g : f.test.images) total += g.objects.size() >= 2 ? g.objects.size() * (g.objects.size() - 1) : 0;
  std::vector<size_t> seen;
  PredictOptions two;
  two.run = {2, [&](size_t done, size_t all) {
               EXPECT_EQ(all, total);
               seen.push_back(done);
               return true;
             }};
  auto parallel = predictDataset(f.model, f.test, f.vectors, two);
  ASSERT_TRUE(parallel) << parallel.error().what();
  ASSERT_FALSE(seen.empty());
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_EQ(seen.back(), total);
  EXPECT_GT(seen.size(), 10u);  // the large image moves the count while it runs, not once at its end
  PredictOptions one;
  one.run.threads = 1;
  auto serial = predictDataset(f.model, f.test, f.vectors, one);
  ASSERT_TRUE(serial);
  for (const SceneGraph& g : f.test.images) {
    const ScoreTable &a = parallel->images.at(g.id), &b = serial->images.at(g.id);
    ASSERT_EQ(a.objects(), b.objects());
    for (int r = 0; r < a.rows(); ++r)
      for (int p = 0; p < a.predicates(); ++p) ASSERT_EQ(a.at(r, p), b.at(r, p)) << g.id << " row " << r;
  }
}

}  // namespace
}  // namespace ogsgg
