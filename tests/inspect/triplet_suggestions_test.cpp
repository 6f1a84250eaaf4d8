// Suggestions never contradict the annotation under the ontology, and leave out what is annotated or rejected.

#include "core/inspect/triplet_suggestions.h"

#include <gtest/gtest.h>

#include "tests/eval/eval_fixture.h"

namespace ogsgg {
namespace {

class Suggestions : public test::TeresaEval {
 protected:
  // person 0, chair 1, chair 2, cup 3; annotated: person 0 sitting on chair 1.
  SceneGraph scene() const { return image("1", {"person", "chair", "chair", "cup"}, {t(0, "sitting on", 1)}); }
};

TEST_F(Suggestions, NothingTheAnnotationRulesOut) {
  const SceneGraph g = scene();
  // The model likes a second chair under the person (sitting on is functional), the chair sitting on the
  // person (outside the domain), the annotated triplet itself, and two fine ones.
  const ScoreTable s = scores(4, {{0, 2, "sitting on", 0.95f}, {1, 0, "sitting on", 0.9f}, {0, 1, "sitting on", 0.8f}, {0, 3, "holding", 0.7f},
                                  {1, 2, "next to", 0.6f}});
  const auto out = suggestTriplets(*onto, data, g, s, 10);
  std::set<Triplet> got;
  for (const Suggestion& x : out) got.insert(x.triplet);
  EXPECT_FALSE(got.count(t(0, "sitting on", 2)));
  EXPECT_FALSE(got.count(t(1, "sitting on", 0)));
  EXPECT_FALSE(got.count(t(0, "sitting on", 1)));
  ASSERT_TRUE(got.count(t(0, "holding", 3)));
  ASSERT_TRUE(got.count(t(1, "next to", 2)));
  EXPECT_EQ(out.front().triplet, t(0, "holding", 3));  // best first
  // next to is symmetric: its twin is the same fact, not offered even when the model likes it too.
  EXPECT_FALSE(got.count(t(2, "next to", 1)));
  ScoreTable both = s;
  both.at(ScoreTable::rowOf(2, 1, 4), pred("next to")) = 0.5f;
  for (const Suggestion& x : suggestTriplets(*onto, data, g, both, 10)) EXPECT_NE(x.triplet, t(2, "next to", 1));
  // The limit, and a rejected suggestion is not offered again.
  EXPECT_EQ(suggestTriplets(*onto, data, g, s, 1).size(), 1u);
  const auto again = suggestTriplets(*onto, data, g, s, 10, {t(0, "holding", 3)});
  for (const Suggestion& x : again) EXPECT_NE(x.triplet, t(0, "holding", 3));
  ASSERT_FALSE(again.empty());
  EXPECT_EQ(again.front().triplet, t(1, "next to", 2));
}

TEST_F(Suggestions, AWrongShapeGivesNone) {
  EXPECT_TRUE(suggestTriplets(*onto, data, scene(), scores(3, {}), 5).empty());
}

}  // namespace
}  // namespace ogsgg
