// `ogsgg evaluate` on scores written by the test: direct ontology-predicate scores, and source
// (VG) predicate scores adapted through the predicate map.

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/scores/score_table.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/util/text.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

using test::CliRun;
using test::ogsgg;

const std::string kTeresa = test::repoPath("ontologies/teresa.owl");
const std::string kTest = test::repoPath("tests/data/scenes/teresa-check.json");  // predicates: sitting on, on top of, next to

// Scores that put each image's GT first.
ScoreSet perfectScores(const Dataset& ds, int columns, const std::vector<int>& columnOf) {
  ScoreSet set;
  for (const SceneGraph& g : ds.images) {
    const int n = static_cast<int>(g.objects.size());
    ScoreTable t(n, columns, -1.0f);
    for (const Triplet& x : g.triplets) t.at(ScoreTable::rowOf(x.s, x.o, n), columnOf[static_cast<size_t>(x.p)]) = 2.0f;
    set.images[g.id] = std::move(t);
  }
  return set;
}

TEST(EvaluateCli, DirectScoresAllLevels) {
  const std::string dir = test::scratchDir("cli-evaluate");
  auto ds = readOgsggJson(kTest, defaultNamesPath(kTest));
  ASSERT_TRUE(ds);
  ASSERT_TRUE(writeScores(perfectScores(*ds, 3, {0, 1, 2}), dir + "/scores.zip"));
  const CliRun r = ogsgg("evaluate --ontology " + kTeresa + " --test " + kTest + " --scores " + dir + "/scores.zip -o " + dir + "/report.md");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("Predicate detection, 2 images"));
  EXPECT_THAT(r.out, ::testing::ContainsRegex("scores +constraints +50.0"));
  std::string md;
  ASSERT_TRUE(readFile(dir + "/report.md", md));
  // "none" finds every GT triplet at K = 20: R@K = 100.0.
  EXPECT_THAT(md, HasSubstr("| scores | none | 100.0 |"));
  // Image 2's only GT triplet (cup sitting on chair) is outside C: "constraints" loses it, so the
  // per-image mean is (100 + 0) / 2, and the global variant 3 of 4.
  EXPECT_THAT(md, HasSubstr("| scores | constraints | 50.0 |"));
  EXPECT_THAT(r.out, ::testing::ContainsRegex("constraints +75.0"));
}

TEST(EvaluateCli, SourcePredicateScoresThroughTheMap) {
  const std::string dir = test::scratchDir("cli-evaluate-map");
  auto ds = readOgsggJson(kTest, defaultNamesPath(kTest));
  ASSERT_TRUE(ds);
  // Source columns: VG predicate names (the map's sources and one more).
  std::ofstream(dir + "/vg-names.json") << R"({"objs": [], "attrs": [], "rels": ["near", "on", "sitting on", "wearing", "in front of",
                                              "under", "behind", "above", "carrying", "holding"]})";
  ASSERT_TRUE(writeScores(perfectScores(*ds, 10, {2, 1, 0}), dir + "/vg-scores.zip"));
  CliRun r = ogsgg("evaluate --ontology " + kTeresa + " --test " + kTest + " --scores " + dir + "/vg-scores.zip --predicate-map " +
                   test::repoPath("tests/data/scenes/teresa-map.toml") + " --source-names " + dir + "/vg-names.json --post none --K 5");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("R@K (k = 1) @5"));
  // "sitting on" scores feed both "sitting at" and "sitting on"; every GT triplet is still found.
  EXPECT_THAT(r.out, ::testing::ContainsRegex("vg-scores +none +100.0"));
  r = ogsgg("evaluate --ontology " + kTeresa + " --test " + kTest + " --scores " + dir + "/vg-scores.zip --predicate-map " +
            test::repoPath("tests/data/scenes/teresa-map.toml"));
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("--source-names"));
}

TEST(EvaluateCli, WrongScoreShapeIsNamed) {
  const std::string dir = test::scratchDir("cli-evaluate-bad");
  ScoreSet set;
  set.images["1"] = ScoreTable(3, 3, 0.f);  // image 1 has 4 objects
  set.images["2"] = ScoreTable(2, 3, 0.f);
  ASSERT_TRUE(writeScores(set, dir + "/s.zip"));
  CliRun r = ogsgg("evaluate --ontology " + kTeresa + " --test " + kTest + " --scores " + dir + "/s.zip");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("image 1: 6 score rows, but its 4 objects make n(n-1) = 12 pairs"));
  r = ogsgg("evaluate --ontology " + kTeresa + " --test " + kTest + " --scores " + dir + "/s.zip --post strict");
  EXPECT_EQ(r.code, 1);
  r = ogsgg("evaluate --ontology " + kTeresa + " --test " + kTest + " --scores " + dir + "/s.zip --K 0");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("--K: \"0\" is not a positive integer"));
}

}  // namespace
}  // namespace ogsgg
