// The predicate picker's logic without the studio (core/ontology/pair_predicates, issue 28): each predicate tried
// as one more triplet of the whole image, objects named as everywhere else; and a fact stated the other way round.

#include "core/ontology/pair_predicates.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const PairPredicate& find(const std::vector<PairPredicate>& options, const std::string& name) {
  for (const PairPredicate& p : options)
    if (p.name == name) return p;
  static const PairPredicate none{"(missing)"};
  return none;
}

TEST(PairPredicates, ReasonsWarningsAndOrder) {
  auto onto = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  ASSERT_TRUE(onto) << onto.error().what();
  const Vocabulary classes({"person", "chair", "cup"}), predicates({"sitting on"});
  SceneGraph g;
  g.objects = {{0, {0, 0, 10, 10}}, {1, {20, 0, 10, 10}}, {1, {40, 0, 10, 10}}, {2, {60, 0, 5, 5}}};  // person 1, chair 1, chair 2, cup 1
  g.triplets = {{0, 0, 1}};                                                                         // person 1 sitting on chair 1
  const auto second = pairPredicates(*onto, classes, predicates, g, 0, 2);
  EXPECT_THAT(find(second, "sitting on").warning, HasSubstr("functional"));
  EXPECT_THAT(find(second, "sitting on").warning, HasSubstr("chair 2"));
  EXPECT_TRUE(find(second, "sitting on").allowed);
  const auto cup = pairPredicates(*onto, classes, predicates, g, 3, 2);
  EXPECT_FALSE(find(cup, "sitting on").allowed);
  EXPECT_THAT(find(cup, "sitting on").reason, StartsWith("cup 1 sitting on chair 2:"));
  // Allowed without a clash first, then clashes, then the refused.
  int stage = 0;
  for (const PairPredicate& p : second) {
    const int s = !p.allowed ? 2 : p.warning.empty() || p.warning == "already annotated" ? 0 : 1;
    EXPECT_GE(s, stage) << p.name;
    stage = s;
  }
  EXPECT_EQ(find(pairPredicates(*onto, classes, predicates, g, 0, 1), "sitting on").warning, "already annotated");
}

TEST(PairPredicates, TheOtherStatementOfAFact) {
  auto onto = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  ASSERT_TRUE(onto);
  const Vocabulary classes({"cup", "table"}), predicates({"on top of", "below", "next to"});
  SceneGraph g;
  g.objects = {{0, {0, 0, 10, 10}}, {1, {0, 10, 50, 10}}};
  const auto below = otherStatement(*onto, classes, predicates, g, {0, 0, 1});  // cup on top of table
  ASSERT_TRUE(below);
  EXPECT_EQ(*below, (Triplet{1, 1, 0}));  // table below cup
  const auto next = otherStatement(*onto, classes, predicates, g, {0, 2, 1});
  ASSERT_TRUE(next);
  EXPECT_EQ(*next, (Triplet{1, 2, 0}));  // symmetric: swapped
}

// Issue 29: a ∀ class restriction refuses a predicate as a domain would, a ≤ 1 one warns as a functional one; the
// paper's semantics offers both plainly.
TEST(PairPredicates, ClassRestrictionsRefuseAndWarn) {
  auto onto = Ontology::load(test::repoPath("tests/data/ontology/kitchen-restrictions.ttl"));
  ASSERT_TRUE(onto) << onto.error().what();
  const Vocabulary classes({"person", "chair", "drawer", "knob"}), predicates({"sitting on"});
  SceneGraph g;
  g.objects = {{0, {0, 0, 10, 10}}, {1, {20, 0, 10, 10}}, {1, {40, 0, 10, 10}}, {2, {60, 0, 20, 20}}, {3, {65, 5, 3, 3}}};
  g.triplets = {{0, 0, 1}};  // person 1 sitting on chair 1
  const PairPredicate part = find(pairPredicates(*onto, classes, predicates, g, 3, 4), "has part");
  EXPECT_FALSE(part.allowed);
  EXPECT_THAT(part.reason, HasSubstr("drawer 1 has part knob 1: drawer says \u2200 has part.handle; knob 1 is a knob"));
  const PairPredicate second = find(pairPredicates(*onto, classes, predicates, g, 0, 2), "sitting on");
  EXPECT_TRUE(second.allowed);
  EXPECT_THAT(second.warning, HasSubstr("person 1 has 2 (chair 1, chair 2) where person says \u2264 1 sitting on"));
  EXPECT_TRUE(find(pairPredicates(*onto, classes, predicates, g, 3, 4, Semantics::Paper), "has part").allowed);
  EXPECT_TRUE(find(pairPredicates(*onto, classes, predicates, g, 0, 2, Semantics::Paper), "sitting on").warning.empty());
}

}  // namespace
}  // namespace ogsgg
