// `ogsgg evaluate` on scores written by the test: direct ontology-predicate scores, and source
// (VG) predicate scores adapted through the predicate map.

#include <fstream>

#include <gmock/gmock.h>
#include <nlohmann/json.hpp>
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

namespace ogsgg {
namespace {

// Issue 30: SGDet of a model's own output, Scene-Graph-Benchmark's custom_prediction.json (tests/data/scenes/kitchen-sgb).
// One robot image: person 1
// sitting on chair 1. The model found the person and chair 1 (boxes a pixel or two off) and a chair 2 elsewhere, and
// scores three pairs for "sitting on": chair 1 → person 0.95, person → chair 2 0.93, person → chair 1 0.90.
// By hand, at k = 1:
//   none:        the ranking is those three: R@1 = 0, R@2 = 0, R@3 = 1 (third place matches);
//   constraints: chair 1 → person is outside C (the domain of sitting on is person): R@1 = 0, R@2 = 1;
//   axioms:      sitting on is functional: person → chair 2 is accepted first, person → chair 1 culled: R@K = 0.
// mR@K: the recall of "sitting on" over the test set's 8 predicates.
TEST(EvaluateCli, PredictionsWithTheirOwnBoxesGiveHandCheckedSgdet) {
  const std::string dir = test::scratchDir("sgb-predictions");
  const std::string testSet = test::repoPath("tests/data/scenes/kitchen-sgb/test.json");  // person 1 sitting on chair 1
  const std::string predictions = test::repoPath("tests/data/scenes/kitchen-sgb/custom_prediction.json");  // custom_data_info.json beside
  const test::CliRun r = test::ogsgg("evaluate --ontology " + test::repoPath("ontologies/teresa.owl") + " --test " + testSet + " --predictions " +
                                     predictions + " --K 1,2,3 -o " + dir + "/sgdet.json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, ::testing::HasSubstr("the model's predicates flying over are not the test set's"));
  std::string text;
  ASSERT_TRUE(readFile(dir + "/sgdet.json", text));
  const nlohmann::json j = nlohmann::json::parse(text);
  const std::map<std::string, std::vector<double>> expected{{"none", {0, 0, 1}}, {"constraints", {0, 1, 1}}, {"axioms", {0, 0, 0}}};
  ASSERT_EQ(j["sgdet"]["rows"].size(), 3u) << text;
  for (const auto& row : j["sgdet"]["rows"]) {
    const std::vector<double>& want = expected.at(row["post"].get<std::string>());
    ASSERT_EQ(row["metrics"].size(), 3u);
    for (size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(row["metrics"][i]["K"].get<int>(), static_cast<int>(i) + 1);
      EXPECT_DOUBLE_EQ(row["metrics"][i]["R"].get<double>(), want[i]) << row["post"] << " K=" << i + 1;
      EXPECT_DOUBLE_EQ(row["metrics"][i]["mR"].get<double>(), want[i] / 8) << row["post"] << " K=" << i + 1;
    }
  }
  EXPECT_EQ(j["sgdet"]["images"].get<int>(), 1);
  // The same output under other names (the model's "human", "seat", "sits on"): through a predicate and a class map,
  // the same values; without them, nothing matches and the unknown predicates are named.
  const std::string renamed = " --prediction-info " + test::repoPath("tests/data/scenes/kitchen-sgb/renamed_data_info.json");
  const std::string maps = " --predicate-map " + test::repoPath("tests/data/scenes/kitchen-sgb/renamed-map.toml") + " --class-map " +
                           test::repoPath("tests/data/scenes/kitchen-sgb/renamed-map.toml");
  const test::CliRun mapped = test::ogsgg("evaluate --ontology " + test::repoPath("ontologies/teresa.owl") + " --test " + testSet + " --predictions " +
                                          predictions + renamed + maps + " --K 1,2,3 -o " + dir + "/mapped.json");
  ASSERT_EQ(mapped.code, 0) << mapped.out;
  std::string mappedText;
  ASSERT_TRUE(readFile(dir + "/mapped.json", mappedText));
  EXPECT_EQ(nlohmann::json::parse(mappedText)["sgdet"], j["sgdet"]);
  EXPECT_THAT(mapped.out, ::testing::HasSubstr("the model's predicates flies over are not the test set's"));
  const test::CliRun unmapped = test::ogsgg("evaluate --ontology " + test::repoPath("ontologies/teresa.owl") + " --test " + testSet + " --predictions " +
                                            predictions + renamed + " --K 1,2,3 -o " + dir + "/unmapped.json");
  ASSERT_EQ(unmapped.code, 0) << unmapped.out;
  EXPECT_THAT(unmapped.out, ::testing::HasSubstr("sits on, carries, flies over are not the test set's"));
  std::string unmappedText;
  ASSERT_TRUE(readFile(dir + "/unmapped.json", unmappedText));
  const nlohmann::json unmappedReport = nlohmann::json::parse(unmappedText);  // (held: a loop over a temporary's member would dangle)
  for (const auto& row : unmappedReport["sgdet"]["rows"])
    for (const auto& m : row["metrics"]) EXPECT_EQ(m["R"].get<double>(), 0.0);
  // What is wrong in such a file is named.
  std::ofstream(dir + "/bad_prediction.json") << R"({"0": {"bbox": [[1, 2, 3, 4]], "bbox_labels": [7], "bbox_scores": [0.5], "rel_pairs": [], "rel_all_scores": []}})";
  const test::CliRun bad = test::ogsgg("evaluate --ontology " + test::repoPath("ontologies/teresa.owl") + " --test " + testSet + " --predictions " +
                                       dir + "/bad_prediction.json --prediction-info " +
                                       test::repoPath("tests/data/scenes/kitchen-sgb/custom_data_info.json"));
  EXPECT_NE(bad.code, 0);
  EXPECT_THAT(bad.out, ::testing::HasSubstr("bad_prediction.json (0.bbox_labels[0]): is not a class index of ind_to_classes"));
}

}  // namespace
}  // namespace ogsgg
