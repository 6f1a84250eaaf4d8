// The paper's rarest-predicate stratified split, on seeded synthetic datasets.

#include "core/pipeline/stratifier.h"

#include <cmath>
#include <random>
#include <set>

#include <gtest/gtest.h>

#include "core/pipeline/dataset_stats.h"

namespace ogsgg {
namespace {

// n images; predicate p occurs with probability falling as p grows (a long tail, as VG).
Dataset longTail(size_t n, int predicates, unsigned seed) {
  std::mt19937 rng(seed);
  Dataset ds;
  ds.classes = Vocabulary({"a", "b"});
  for (int p = 0; p < predicates; ++p) ds.predicates.add("p" + std::to_string(p));
  for (size_t i = 0; i < n; ++i) {
    SceneGraph g;
    g.id = std::to_string(i);
    g.width = g.height = 100;
    g.objects = {{0, {}}, {1, {}}, {0, {}}};
    std::uniform_real_distribution<double> u(0, 1);
    for (int p = 0; p < predicates; ++p)
      if (u(rng) < 0.6 / (1 + p)) g.triplets.push_back({static_cast<int>(p % 2), p, 2});
    ds.images.push_back(std::move(g));
  }
  return ds;
}

std::set<int> predicatesOf(const Dataset& d) {
  std::set<int> out;
  for (const auto& g : d.images)
    for (const auto& t : g.triplets) out.insert(t.p);
  return out;
}

class Stratify : public ::testing::TestWithParam<unsigned> {};

TEST_P(Stratify, EveryPredicateOfTwoImagesIsInBothSplits) {
  const Dataset ds = longTail(400, 25, GetParam());
  const StratifiedSplit split = stratifiedSplit(ds, 0.1, 7);
  const DatasetStats stats = computeStats(ds);
  const auto train = predicatesOf(split.first), val = predicatesOf(split.second);
  for (int p = 0; p < ds.predicates.size(); ++p) {
    if (stats.imagesPerPredicate[static_cast<size_t>(p)] < 2) continue;
    EXPECT_TRUE(train.count(p)) << "p" << p << " missing from train";
    EXPECT_TRUE(val.count(p)) << "p" << p << " missing from val";
  }
  EXPECT_EQ(split.first.images.size() + split.second.images.size(), ds.images.size());
}

TEST_P(Stratify, EachBucketWithinOneImageOfTheRatio) {
  const Dataset ds = longTail(300, 20, GetParam());
  for (double ratio : {0.1, 0.25, 0.5}) {
    const StratifiedSplit split = stratifiedSplit(ds, ratio, 1);
    size_t total = 0;
    for (const SplitBucket& b : split.buckets) {
      EXPECT_LT(std::abs(static_cast<double>(b.toSecond) - ratio * static_cast<double>(b.images.size())), 1.0)
          << "bucket of p" << b.predicate << " with " << b.images.size() << " images";
      total += b.images.size();
    }
    EXPECT_EQ(total, ds.images.size());
    size_t second = 0;
    for (const SplitBucket& b : split.buckets) second += b.toSecond;
    EXPECT_EQ(second, split.second.images.size());
  }
}

TEST_P(Stratify, SameSeedSameSplit) {
  const Dataset ds = longTail(200, 15, GetParam());
  auto ids = [](const Dataset& d) {
    std::vector<std::string> out;
    for (const auto& g : d.images) out.push_back(g.id);
    return out;
  };
  const StratifiedSplit a = stratifiedSplit(ds, 0.2, 42), b = stratifiedSplit(ds, 0.2, 42), c = stratifiedSplit(ds, 0.2, 43);
  EXPECT_EQ(ids(a.second), ids(b.second));
  EXPECT_EQ(ids(a.first), ids(b.first));
  EXPECT_NE(ids(a.second), ids(c.second));
}

INSTANTIATE_TEST_SUITE_P(Seeds, Stratify, ::testing::Values(1u, 2u, 3u, 20221u));

TEST(Stratify, BucketsFollowTheRarestPredicate) {
  Dataset ds;
  ds.classes = Vocabulary({"x"});
  ds.predicates = Vocabulary({"common", "rare"});
  for (int i = 0; i < 10; ++i) {
    SceneGraph g;
    g.id = std::to_string(i);
    g.objects = {{0, {}}, {0, {}}};
    g.triplets = {{0, 0, 1}};
    if (i < 2) g.triplets.push_back({1, 1, 0});
    ds.images.push_back(g);
  }
  const StratifiedSplit split = stratifiedSplit(ds, 0.5, 3);
  ASSERT_EQ(split.buckets.size(), 2u);
  EXPECT_EQ(split.buckets[0].predicate, 1);  // the rare one first: its 2 images
  EXPECT_EQ(split.buckets[0].images.size(), 2u);
  EXPECT_EQ(split.buckets[0].toSecond, 1u);
  EXPECT_EQ(split.buckets[1].images.size(), 8u);  // the rest, recounted
  EXPECT_EQ(split.buckets[1].toSecond, 4u);
}

TEST(DatasetStats, PaperDefinitions) {
  Dataset ds;
  ds.classes = Vocabulary({"x"});
  ds.predicates = Vocabulary({"p", "q"});
  SceneGraph a;
  a.objects = {{0, {}}, {0, {}}, {0, {}}, {0, {}}};  // object 3 is in no triplet
  a.triplets = {{0, 0, 1}, {0, 1, 1}, {1, 0, 2}};
  SceneGraph b;
  b.objects = {{0, {}}, {0, {}}};
  b.triplets = {{1, 1, 0}};
  ds.images = {a, b};
  const DatasetStats s = computeStats(ds);
  EXPECT_EQ(s.images, 2u);
  EXPECT_DOUBLE_EQ(s.connectedObjectsPerImage, (3 + 2) / 2.0);
  EXPECT_DOUBLE_EQ(s.tripletsPerImage, 2.0);
  EXPECT_DOUBLE_EQ(s.annotatedPairsPerImage, (2 + 1) / 2.0);
  EXPECT_DOUBLE_EQ(s.percentPairsAnnotated, 100.0 * 3 / (3 * 2 + 2 * 1));
  EXPECT_EQ(s.tripletsPerPredicate, (std::vector<size_t>{2, 2}));
  EXPECT_EQ(s.imagesPerPredicate, (std::vector<size_t>{1, 2}));
  const std::string table = statsTable({{"Base", s}});
  EXPECT_NE(table.find("% pairs with annotations"), std::string::npos);
  EXPECT_NE(table.find("37.50"), std::string::npos);
}

}  // namespace
}  // namespace ogsgg
