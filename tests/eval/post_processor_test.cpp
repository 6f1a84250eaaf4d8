// The three post-processing levels on hand-made scores, with the reasons they give.

#include "core/eval/post_processor.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/eval/eval_fixture.h"
#include "tests/ontology/turtle_fixture.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

class Post : public test::TeresaEval {
 protected:
  PostResult run(PostLevel level, const SceneGraph& g, const ScoreTable& s, int k = 8, int limit = 0) const {
    PostProcessor post(*onto, postBinding(), level);
    PostResult r;
    post.run(g, s, k, limit, r, true);
    return r;
  }
  static bool has(const PostResult& r, int s, int p, int o) {
    return std::any_of(r.ranked.begin(), r.ranked.end(), [&](const RankedTriplet& t) { return t.s == s && t.p == p && t.o == o; });
  }
};

TEST_F(Post, NoneRanksEverythingFinite) {
  const SceneGraph g = image("1", {"cup", "chair"}, {});
  const ScoreTable s = scores(2, {{0, 1, "sitting on", 0.9f}, {0, 1, "on top of", 0.5f}, {1, 0, "holding", 0.2f}});
  const PostResult r = run(PostLevel::None, g, s);
  ASSERT_EQ(r.ranked.size(), 3u);
  EXPECT_EQ(r.ranked[0].p, pred("sitting on"));
  EXPECT_TRUE(r.pruned.empty());
}

TEST_F(Post, ConstraintsPruneOutsideCWithTheReason) {
  const SceneGraph g = image("1", {"cup", "chair"}, {});
  const ScoreTable s = scores(2, {{0, 1, "sitting on", 0.9f}, {0, 1, "next to", 0.5f}, {1, 0, "holding", 0.2f}});
  const PostResult r = run(PostLevel::Constraints, g, s);
  ASSERT_EQ(r.ranked.size(), 1u);
  EXPECT_EQ(r.ranked[0].p, pred("next to"));
  ASSERT_EQ(r.pruned.size(), 2u);
  EXPECT_EQ(r.pruned[0].axiom, "the domain of sitting on is person; the subject is a cup");
  EXPECT_EQ(r.pruned[1].axiom, "the domain of holding is person; the subject is a chair");
}

TEST_F(Post, AxiomsCullTheSecondSeatOfAFunctionalPredicate) {
  // The paper's example: (person 1, sitting on, chair 1) 0.78 is accepted, (person 1, sitting on, chair 2) -0.4 pruned.
  const SceneGraph g = image("1", {"person", "chair", "chair"}, {});
  const ScoreTable s = scores(3, {{0, 1, "sitting on", 0.78f}, {0, 2, "sitting on", -0.4f}});
  const PostResult r = run(PostLevel::Axioms, g, s);
  ASSERT_EQ(r.ranked.size(), 1u);
  EXPECT_EQ(r.ranked[0].o, 1);
  ASSERT_EQ(r.pruned.size(), 1u);
  EXPECT_EQ(r.pruned[0].o, 2);
  EXPECT_EQ(r.pruned[0].axiom, "sitting on is functional");
  ASSERT_TRUE(r.pruned[0].conflict.has_value());
  EXPECT_EQ(r.pruned[0].conflict->o, 1);
  // The constraints level keeps both.
  EXPECT_EQ(run(PostLevel::Constraints, g, s).ranked.size(), 2u);
}

TEST_F(Post, InverseFunctionalAndImpliedTriplets) {
  // person 0, person 1, chair 2: both sit on the chair; sitting on is inverse functional.
  const SceneGraph g = image("1", {"person", "person", "chair"}, {});
  const PostResult r = run(PostLevel::Axioms, g, scores(3, {{0, 2, "sitting on", 0.9f}, {1, 2, "sitting on", 0.8f}}));
  ASSERT_EQ(r.ranked.size(), 1u);
  ASSERT_EQ(r.pruned.size(), 1u);
  EXPECT_EQ(r.pruned[0].axiom, "sitting on is inverse functional");
}

TEST_F(Post, ImpliedInverseIsAcceptedButNotCountedTowardsK) {
  const SceneGraph g = image("1", {"cup", "table", "table"}, {});
  // cup on top of table 1 (0.9) implies table 1 below cup; then table 2 below cup (0.8) conflicts:
  // below is inverse functional and the cup already has its implied "below".
  const ScoreTable s = scores(3, {{0, 1, "on top of", 0.9f}, {2, 0, "below", 0.8f}, {1, 2, "next to", 0.1f}});
  const PostResult r = run(PostLevel::Axioms, g, s, 8, 2);
  EXPECT_EQ(r.counted(), 2);
  ASSERT_EQ(r.ranked.size(), 4u);  // on top of, (implied below), next to, (implied next to)
  EXPECT_TRUE(r.ranked[1].implied);
  EXPECT_EQ(r.ranked[1].p, pred("below"));
  EXPECT_EQ(r.ranked[1].s, 1);
  EXPECT_TRUE(has(r, 2, pred("next to"), 1));  // next to is symmetric
  ASSERT_EQ(r.pruned.size(), 1u);
  EXPECT_EQ(r.pruned[0].axiom, "below is inverse functional");
  EXPECT_TRUE(r.pruned[0].conflict->implied);
}

TEST_F(Post, AlreadyImpliedCandidateIsSkippedNotDuplicated) {
  const SceneGraph g = image("1", {"cup", "table"}, {});
  const PostResult r = run(PostLevel::Axioms, g, scores(2, {{0, 1, "on top of", 0.9f}, {1, 0, "below", 0.7f}}));
  ASSERT_EQ(r.ranked.size(), 2u);
  EXPECT_EQ(r.counted(), 1);
  EXPECT_TRUE(r.pruned.empty());
}

TEST(PostAxioms, AsymmetricReverseIsCulled) {
  auto onto = test::turtleOntology(":Thing4 a owl:Class .\n:partOf a owl:ObjectProperty, owl:AsymmetricProperty .\n");
  ASSERT_TRUE(onto);
  const SceneBinding b = SceneBinding::bind(*onto, Vocabulary({"thing4"}), Vocabulary({"partOf"}));
  PostProcessor post(*onto, {b.predicates, b.classes, b.predicateOf}, PostLevel::Axioms);
  SceneGraph g;
  g.objects = {{0, {}}, {0, {}}};
  ScoreTable s(2, 1);
  s.at(ScoreTable::rowOf(0, 1, 2), 0) = 0.6f;
  s.at(ScoreTable::rowOf(1, 0, 2), 0) = 0.9f;
  PostResult r;
  post.run(g, s, 1, 0, r, true);
  ASSERT_EQ(r.ranked.size(), 1u);
  EXPECT_EQ(r.ranked[0].s, 1);
  ASSERT_EQ(r.pruned.size(), 1u);
  EXPECT_EQ(r.pruned[0].axiom, "partOf is asymmetric");
}

TEST(PostLevels, Names) {
  EXPECT_EQ(*parsePostLevel("axioms"), PostLevel::Axioms);
  EXPECT_STREQ(postLevelName(PostLevel::Constraints), "constraints");
  auto bad = parsePostLevel("strict");
  ASSERT_FALSE(bad);
  EXPECT_THAT(bad.error().message, HasSubstr("unknown post-processing level \"strict\""));
}

}  // namespace
}  // namespace ogsgg
