// `--implied free|count|none` (issue 20), hand-computed on one image: what the axioms level does with the
// inverse / symmetric triplet an accepted one implies, and what that does to R@K.

#include <gtest/gtest.h>

#include "core/eval/metrics.h"
#include "tests/eval/eval_fixture.h"

namespace ogsgg {
namespace {

class Implied : public test::TeresaEval {
 protected:
  // cup 0 on top of table 1, and the table below the cup (both directions annotated, as robot annotators do);
  // chair 2 next to table 1 is ranked second but not annotated.
  SceneGraph g() const { return image("1", {"cup", "table", "chair"}, {t(0, "on top of", 1), t(1, "below", 0)}); }
  ScoreTable s() const { return scores(3, {{0, 1, "on top of", 0.9f}, {2, 1, "next to", 0.8f}, {1, 0, "below", 0.3f}}); }
  PostResult ranked(ImpliedTriplets mode, int limit = 100) const {
    PostProcessor post(*onto, postBinding(), PostLevel::Axioms, mode);
    PostResult r;
    post.run(g(), s(), 1, limit, r);
    return r;
  }
  double recall(ImpliedTriplets mode, int K) const {
    MetricsAccumulator acc(data.predicates.size(), {1, 2, 3}, 1, RecallDivisor::MinKGt);
    acc.add(3, g().triplets, {}, ranked(mode));
    return acc.values(K).recall;
  }
};

TEST_F(Implied, FreeAddsTheImpliedTripletsOutsideTheTopK) {
  const PostResult r = ranked(ImpliedTriplets::Free);
  // on top of, (below, implied), next to, (next to reversed, implied: symmetric); the ranked "below" is already in.
  ASSERT_EQ(r.ranked.size(), 4u);
  EXPECT_TRUE(r.ranked[1].implied);
  EXPECT_EQ(r.ranked[1].p, pred("below"));
  EXPECT_EQ(r.counted(), 2);
  // At K = 1 both annotated triplets are matched though one place was given: 2 / min(1, 2) = 2.0 (why `free` flatters).
  EXPECT_DOUBLE_EQ(recall(ImpliedTriplets::Free, 1), 2.0);
  EXPECT_DOUBLE_EQ(recall(ImpliedTriplets::Free, 2), 1.0);
}

TEST_F(Implied, CountGivesTheImpliedTripletAPlace) {
  const PostResult r = ranked(ImpliedTriplets::Count);
  ASSERT_EQ(r.ranked.size(), 4u);
  EXPECT_TRUE(r.impliedCount);
  EXPECT_EQ(r.counted(), 4);
  // K = 1: on top of only (1 / 1); K = 2: on top of and the implied below (2 / 2).
  EXPECT_DOUBLE_EQ(recall(ImpliedTriplets::Count, 1), 1.0);
  EXPECT_DOUBLE_EQ(recall(ImpliedTriplets::Count, 2), 1.0);
  // With a limit, an implied triplet that would take a place past it is left out.
  const PostResult two = ranked(ImpliedTriplets::Count, 3);
  EXPECT_EQ(two.counted(), 3);
  EXPECT_EQ(two.ranked.size(), 3u);  // on top of, below (implied), next to; its implied reverse has no place
}

TEST_F(Implied, NoneAddsNothing) {
  const PostResult r = ranked(ImpliedTriplets::None);
  // on top of, next to, then the model's own "below" at 0.3 (counted, not implied).
  ASSERT_EQ(r.ranked.size(), 3u);
  for (const RankedTriplet& x : r.ranked) EXPECT_FALSE(x.implied);
  EXPECT_EQ(r.ranked[2].p, pred("below"));
  EXPECT_DOUBLE_EQ(recall(ImpliedTriplets::None, 1), 1.0);
  EXPECT_DOUBLE_EQ(recall(ImpliedTriplets::None, 2), 0.5);  // next to took the second place
  EXPECT_DOUBLE_EQ(recall(ImpliedTriplets::None, 3), 1.0);
}

TEST_F(Implied, OtherLevelsIgnoreTheMode) {
  for (ImpliedTriplets mode : {ImpliedTriplets::Free, ImpliedTriplets::Count, ImpliedTriplets::None}) {
    PostProcessor post(*onto, postBinding(), PostLevel::Constraints, mode);
    PostResult r;
    post.run(g(), s(), 1, 100, r);
    EXPECT_EQ(r.ranked.size(), 3u);
    EXPECT_FALSE(r.impliedCount);
  }
}

TEST_F(Implied, NamesAndReportRows) {
  EXPECT_EQ(*parseImplied("count"), ImpliedTriplets::Count);
  EXPECT_FALSE(parseImplied("counted"));
  EXPECT_NE(parseImplied("x").error().message.find("free, count, none"), std::string::npos);
  EvaluationRow row{"m", PostLevel::Axioms, {}, ImpliedTriplets::Count};
  EXPECT_EQ(postName(row), "axioms (implied counted)");
  row.implied = ImpliedTriplets::Free;
  EXPECT_EQ(postName(row), "axioms");
  row.level = PostLevel::None;
  row.implied = ImpliedTriplets::None;
  EXPECT_EQ(postName(row), "none");
}

}  // namespace
}  // namespace ogsgg
