// Paired bootstrap over test images (issue 20), on hand-made per-image values.

#include "core/eval/bootstrap.h"

#include <cmath>

#include <gtest/gtest.h>

namespace ogsgg {
namespace {

ImageValues recalls(std::vector<double> r) {
  ImageValues v;
  v.recall = std::move(r);
  v.predicates = 1;
  v.perPredicate.assign(v.recall.begin(), v.recall.end());
  return v;
}

TEST(Bootstrap, IdenticalArmsGiveZero) {
  const ImageValues a = recalls({0.1, 0.5, 0.9, 0.3});
  auto r = pairedBootstrap(a, a, BootstrapMetric::Recall, 1000, 1);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->difference, 0);
  EXPECT_EQ(r->low, 0);
  EXPECT_EQ(r->high, 0);
  EXPECT_FALSE(r->excludesZero());
  EXPECT_EQ(r->resamples, 1000);
}

TEST(Bootstrap, AConstantShiftIsExactAndExcludesZero) {
  // Every image gains 0.1: every resample's difference is 0.1, whatever images it draws.
  const ImageValues a = recalls({0.1, 0.5, 0.9, 0.3}), b = recalls({0.2, 0.6, 1.0, 0.4});
  auto r = pairedBootstrap(a, b, BootstrapMetric::Recall, 500, 7);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r->difference, 0.1, 1e-12);
  EXPECT_NEAR(r->low, 0.1, 1e-12);
  EXPECT_NEAR(r->high, 0.1, 1e-12);
  EXPECT_TRUE(r->excludesZero());
}

TEST(Bootstrap, OneImageOfTwoIsNoEvidence) {
  // b gains 1 on image 0 only: a resample's difference is the share of image 0 in it, 0, 1/2 or 1
  // (probabilities 1/4, 1/2, 1/4); the 95% interval is [0, 1] and holds zero.
  auto r = pairedBootstrap(recalls({0, 0}), recalls({1, 0}), BootstrapMetric::Recall, 2000, 3);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->difference, 0.5);
  EXPECT_DOUBLE_EQ(r->low, 0);
  EXPECT_DOUBLE_EQ(r->high, 1);
  EXPECT_FALSE(r->excludesZero());
}

TEST(Bootstrap, MeanRecallAveragesEachPredicateOverTheImagesThatHaveIt) {
  // Two predicates: image 0 has p0 (recall 1); image 1 has p0 (0) and p1 (1).
  ImageValues v;
  v.predicates = 2;
  v.recall = {1, 0.5};
  v.perPredicate = {1, std::nanf(""), 0, 1};
  EXPECT_DOUBLE_EQ(metricOf(v, BootstrapMetric::MeanRecall, {0, 1}), (0.5 + 1.0) / 2);
  EXPECT_DOUBLE_EQ(metricOf(v, BootstrapMetric::MeanRecall, {0, 0}), (1.0 + 0) / 2);  // p1 absent from the sample
  EXPECT_DOUBLE_EQ(metricOf(v, BootstrapMetric::Recall, {1, 1, 0}), (0.5 + 0.5 + 1) / 3);
}

TEST(Bootstrap, SameSeedSameIntervalOtherSeedOther) {
  const ImageValues a = recalls({0.1, 0.5, 0.9, 0.3, 0.2, 0.7}), b = recalls({0.3, 0.4, 1.0, 0.6, 0.1, 0.9});
  auto x = pairedBootstrap(a, b, BootstrapMetric::Recall, 1000, 11), y = pairedBootstrap(a, b, BootstrapMetric::Recall, 1000, 11),
       z = pairedBootstrap(a, b, BootstrapMetric::Recall, 1000, 12);
  ASSERT_TRUE(x && y && z);
  EXPECT_EQ(x->low, y->low);
  EXPECT_EQ(x->high, y->high);
  EXPECT_TRUE(x->low != z->low || x->high != z->high);
  EXPECT_LE(x->low, x->difference);
  EXPECT_GE(x->high, x->difference);
}

TEST(Bootstrap, MeanOverSeedsAndBadInput) {
  auto m = meanOf({recalls({0, 1}), recalls({1, 1})});
  ASSERT_TRUE(m);
  EXPECT_DOUBLE_EQ(m->recall[0], 0.5);
  EXPECT_DOUBLE_EQ(m->recall[1], 1);
  EXPECT_FALSE(meanOf({recalls({0, 1}), recalls({1})}));
  auto r = pairedBootstrap(recalls({0, 1}), recalls({1}), BootstrapMetric::Recall, 10, 1);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("different images"), std::string::npos);
  EXPECT_FALSE(pairedBootstrap(recalls({}), recalls({}), BootstrapMetric::Recall, 10, 1));
  EXPECT_FALSE(pairedBootstrap(recalls({1}), recalls({1}), BootstrapMetric::Recall, 0, 1));
}

}  // namespace
}  // namespace ogsgg
