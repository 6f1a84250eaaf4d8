// Hand-computed R@K, mR@K and zR@K for each definition and edge case of OG-SGG §4.4.

#include "core/eval/metrics.h"

#include <gtest/gtest.h>

#include "tests/eval/eval_fixture.h"

namespace ogsgg {
namespace {

class Metrics : public test::TeresaEval {
 protected:
  // Ranks with no post-processing, then accumulates one image.
  void add(MetricsAccumulator& acc, const SceneGraph& g, const ScoreTable& s, int k, std::vector<bool> zero = {}) const {
    PostProcessor post(*onto, postBinding(), PostLevel::None);
    PostResult r;
    post.run(g, s, k, 1000, r);
    acc.add(static_cast<int>(g.objects.size()), g.triplets, zero, r);
  }
  // person 0, chair 1, table 2; GT: person sitting on chair, person sitting at table.
  SceneGraph basic() const { return image("1", {"person", "chair", "table"}, {t(0, "sitting on", 1), t(0, "sitting at", 2)}); }
  ScoreTable basicScores() const {
    return scores(3, {{0, 1, "sitting on", 0.9f}, {1, 2, "next to", 0.8f}, {0, 1, "holding", 0.7f}, {0, 2, "sitting at", 0.5f}});
  }
};

TEST_F(Metrics, RecallAtKWithTheMinDivisor) {
  MetricsAccumulator acc(8, {1, 2, 3, 4}, 8, RecallDivisor::MinKGt);
  add(acc, basic(), basicScores(), 8);
  // Ranking: sitting on (GT), next to, holding, sitting at (GT).
  EXPECT_DOUBLE_EQ(acc.values(1).recall, 1.0);  // 1 / min(1, 2)
  EXPECT_DOUBLE_EQ(acc.values(2).recall, 0.5);  // 1 / 2
  EXPECT_DOUBLE_EQ(acc.values(3).recall, 0.5);
  EXPECT_DOUBLE_EQ(acc.values(4).recall, 1.0);
  EXPECT_EQ(acc.values(4).images, 1u);
}

TEST_F(Metrics, GtDivisorOption) {
  MetricsAccumulator acc(8, {1, 4}, 8, RecallDivisor::Gt);
  add(acc, basic(), basicScores(), 8);
  EXPECT_DOUBLE_EQ(acc.values(1).recall, 0.5);  // 1 / |GT|
  EXPECT_DOUBLE_EQ(acc.values(4).recall, 1.0);
}

TEST_F(Metrics, GraphConstraintKeepsEachPairsBest) {
  MetricsAccumulator acc(8, {2, 3}, 1, RecallDivisor::MinKGt);
  add(acc, basic(), basicScores(), 1);
  // k = 1: holding (0.7) is not its pair's best, so sitting at moves up to third.
  EXPECT_DOUBLE_EQ(acc.values(2).recall, 0.5);
  EXPECT_DOUBLE_EQ(acc.values(3).recall, 1.0);
}

TEST_F(Metrics, MeanRecallDividesBySomePredicatesAbsentEverywhere) {
  MetricsAccumulator acc(8, {2, 4}, 8, RecallDivisor::MinKGt);
  add(acc, basic(), basicScores(), 8);
  // K = 2: sitting on 1/1, sitting at 0/1; the other six predicates are in no GT and add zero; / P = 8.
  EXPECT_DOUBLE_EQ(acc.values(2).meanRecall, 1.0 / 8);
  EXPECT_DOUBLE_EQ(acc.values(4).meanRecall, 2.0 / 8);
  EXPECT_TRUE(std::isnan(acc.values(2).perPredicate[pred("holding")]));
  EXPECT_DOUBLE_EQ(acc.values(2).perPredicate[pred("sitting on")], 1.0);
}

TEST_F(Metrics, MeanRecallAveragesEachPredicateOverTheImagesThatHaveIt) {
  MetricsAccumulator acc(8, {1}, 8, RecallDivisor::MinKGt);
  add(acc, basic(), basicScores(), 8);  // sitting on: 1/1 at K = 1; sitting at: 0/1
  const SceneGraph second = image("2", {"person", "chair"}, {t(0, "sitting on", 1)});
  add(acc, second, scores(2, {{1, 0, "next to", 0.9f}, {0, 1, "sitting on", 0.2f}}), 8);  // sitting on: 0/1
  // sitting on: (1 + 0) / 2 images; sitting at: 0 / 1 image; sum / 8.
  EXPECT_DOUBLE_EQ(acc.values(1).meanRecall, (0.5 + 0.0) / 8);
  EXPECT_DOUBLE_EQ(acc.values(1).recall, (1.0 + 0.0) / 2);
  EXPECT_DOUBLE_EQ(acc.values(1).recallGlobal, 1.0 / 2);  // Σ matches 1 / Σ divisors (1 + 1)
}

TEST_F(Metrics, EmptyGtAndSingleObjectImagesAreSkipped) {
  MetricsAccumulator acc(8, {1}, 8, RecallDivisor::MinKGt);
  add(acc, basic(), basicScores(), 8);
  add(acc, image("2", {"person", "chair"}, {}), scores(2, {{0, 1, "sitting on", 1}}), 8);
  add(acc, image("3", {"person"}, {t(0, "next to", 0)}), ScoreTable(1, 8), 8);
  EXPECT_EQ(acc.values(1).images, 1u);
  EXPECT_DOUBLE_EQ(acc.values(1).recall, 1.0);
}

TEST_F(Metrics, KSmallerThanGt) {
  // Three GT triplets, K = 2: the divisor is min(2, 3) = 2, so two matches are full recall.
  const SceneGraph g = image("1", {"person", "chair", "table", "cup"}, {t(0, "sitting on", 1), t(0, "sitting at", 2), t(3, "on top of", 2)});
  MetricsAccumulator acc(8, {2, 3}, 8, RecallDivisor::MinKGt);
  add(acc, g, scores(4, {{0, 1, "sitting on", 0.9f}, {3, 2, "on top of", 0.8f}, {0, 2, "sitting at", 0.7f}}), 8);
  EXPECT_DOUBLE_EQ(acc.values(2).recall, 1.0);
  EXPECT_DOUBLE_EQ(acc.values(3).recall, 1.0);
  MetricsAccumulator gt(8, {2}, 8, RecallDivisor::Gt);
  add(gt, g, scores(4, {{0, 1, "sitting on", 0.9f}, {3, 2, "on top of", 0.8f}, {0, 2, "sitting at", 0.7f}}), 8);
  EXPECT_DOUBLE_EQ(gt.values(2).recall, 2.0 / 3);
}

TEST_F(Metrics, PairWithMoreGtPredicatesThanK) {
  // The pair (0, 1) has two GT predicates; with k = 1 it counts as one, and one match is full recall.
  const SceneGraph g = image("1", {"person", "chair"}, {t(0, "sitting on", 1), t(0, "next to", 1)});
  const ScoreTable s = scores(2, {{0, 1, "sitting on", 0.9f}, {0, 1, "next to", 0.8f}});
  MetricsAccumulator k1(8, {5}, 1, RecallDivisor::MinKGt);
  add(k1, g, s, 1);
  EXPECT_DOUBLE_EQ(k1.values(5).recall, 1.0);
  MetricsAccumulator k8(8, {1, 5}, 8, RecallDivisor::MinKGt);
  add(k8, g, s, 8);
  EXPECT_DOUBLE_EQ(k8.values(1).recall, 1.0);  // min(1, 2)
  EXPECT_DOUBLE_EQ(k8.values(5).recall, 1.0);  // both matched
}

TEST_F(Metrics, NanScoresAreNeverRankedNorTakeASlot) {
  const SceneGraph g = image("1", {"person", "chair", "table"}, {t(0, "sitting on", 1), t(0, "sitting at", 2)});
  ScoreTable s = scores(3, {{0, 2, "sitting at", 0.1f}});  // everything else NaN, including the GT sitting on
  MetricsAccumulator acc(8, {1, 100}, 8, RecallDivisor::MinKGt);
  add(acc, g, s, 8);
  EXPECT_DOUBLE_EQ(acc.values(1).recall, 1.0);    // the only finite score is first, and a match
  EXPECT_DOUBLE_EQ(acc.values(100).recall, 0.5);  // the NaN GT is never found
}

TEST_F(Metrics, TiesBreakByPairRowThenColumn) {
  // Equal scores: (0,1) is row 0, (1,0) row 2; at K = 1 the lower row wins, deterministically.
  const SceneGraph g = image("1", {"person", "chair", "table"}, {t(1, "next to", 0)});
  const ScoreTable s = scores(3, {{1, 0, "next to", 0.5f}, {0, 1, "next to", 0.5f}});
  MetricsAccumulator acc(8, {1, 2}, 8, RecallDivisor::MinKGt);
  add(acc, g, s, 8);
  EXPECT_DOUBLE_EQ(acc.values(1).recall, 0.0);
  EXPECT_DOUBLE_EQ(acc.values(2).recall, 1.0);
  // Same pair, equal scores: the lower column first.
  const SceneGraph h = image("2", {"person", "cup"}, {t(0, "holding", 1)});
  MetricsAccumulator acc2(8, {1}, 8, RecallDivisor::MinKGt);
  add(acc2, h, scores(2, {{0, 1, "holding", 0.5f}, {0, 1, "on top of", 0.5f}}), 8);
  EXPECT_DOUBLE_EQ(acc2.values(1).recall, 0.0);  // "on top of" (column 0) before "holding" (column 5)
}

TEST_F(Metrics, ZeroShotRecallOnlyCountsUnseenTriplets) {
  TrainingTriplets train;
  train.add("person", "sitting on", "chair");
  EXPECT_TRUE(train.contains("Person", "sitting_on", "chair"));
  const SceneGraph g = basic();
  std::vector<bool> zero;
  for (const Triplet& x : g.triplets)
    zero.push_back(!train.contains(data.classes.name(g.objects[static_cast<size_t>(x.s)].cls), data.predicates.name(x.p),
                                   data.classes.name(g.objects[static_cast<size_t>(x.o)].cls)));
  EXPECT_EQ(zero, (std::vector<bool>{false, true}));
  MetricsAccumulator acc(8, {1, 4}, 8, RecallDivisor::MinKGt);
  add(acc, g, basicScores(), 8, zero);
  EXPECT_DOUBLE_EQ(acc.values(1).zeroShot, 0.0);  // the zero-shot triplet (sitting at) is 4th
  EXPECT_DOUBLE_EQ(acc.values(4).zeroShot, 1.0);
  EXPECT_EQ(acc.values(4).zeroShotImages, 1u);
  // An image whose GT is all seen in training has an empty zero-shot set: skipped for zR@K.
  MetricsAccumulator seen(8, {1}, 8, RecallDivisor::MinKGt);
  add(seen, image("2", {"person", "chair"}, {t(0, "sitting on", 1)}), scores(2, {{0, 1, "sitting on", 1}}), 8, {false});
  EXPECT_EQ(seen.values(1).zeroShotImages, 0u);
  EXPECT_EQ(seen.values(1).images, 1u);
}

}  // namespace
}  // namespace ogsgg
