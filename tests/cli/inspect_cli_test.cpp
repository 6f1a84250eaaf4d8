// `ogsgg inspect`: one image's graphs, pruned list, metrics, captions and Turtle from a model or a score
// file (the same files either way), and clear errors for what cannot be inspected.

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/ontology/rdf_graph.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/util/text.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_files.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

const std::string kCommon = "inspect --ontology " + test::repoPath("ontologies/teresa.owl") + " --test " +
                            test::repoPath("sample_data/teresa-like/teresa-like.json") + " --image 7 --K 20 ";
const std::string kModel = test::repoPath("resources/models/embedded.safetensors");

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("ogsgg-inspect-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

TEST(InspectCli, AModelAndItsScoreFileGiveTheSameFiles) {
  const fs::path d = scratch("same");
  const auto a = test::ogsgg(kCommon + "--model " + kModel + " -o " + (d / "model").string());
  ASSERT_EQ(a.code, 0) << a.out;
  EXPECT_THAT(a.out, HasSubstr("image 7"));
  const auto p = test::ogsgg("predict --model " + kModel + " --test " + test::repoPath("sample_data/teresa-like/teresa-like.json") + " -o " +
                             (d / "scores.zip").string());
  ASSERT_EQ(p.code, 0) << p.out;
  const auto b = test::ogsgg(kCommon + "--scores " + (d / "scores.zip").string() + " -o " + (d / "scores").string());
  ASSERT_EQ(b.code, 0) << b.out;
  for (const char* f : {"baseline.svg", "baseline.dot", "ogsgg.svg", "ogsgg.dot", "pruned.md", "metrics.md", "captions.txt", "ogsgg.ttl"}) {
    const std::string x = test::slurp((d / "model" / f).string()), y = test::slurp((d / "scores" / f).string());
    EXPECT_FALSE(x.empty()) << f;
    EXPECT_EQ(x, y) << f;
  }
  EXPECT_THAT(test::slurp((d / "model/metrics.md").string()), HasSubstr("| R@20, k=1 |"));
  EXPECT_THAT(test::slurp((d / "model/pruned.md").string()), HasSubstr("# Pruned by OG-SGG (axioms), image 7"));
  auto ttl = RdfGraph::parseFile((d / "model/ogsgg.ttl").string());
  EXPECT_TRUE(ttl) << ttl.error().what();
  fs::remove_all(d);
}

TEST(InspectCli, LabelsThatTurtleCannotHoldAreEscaped) {
  const fs::path d = scratch("labels");
  // A dataset whose class names hold quotes, a backslash, '>' and a newline.
  test::writeBytes((d / "odd.json").string(), R"([{"id": "a b>c", "w": 100, "h": 100, "objs": [{"v": 0, "bb": [0, 0, 10, 10]}, {"v": 1, "bb": [20, 20, 40, 40]}], "rels": []}])");
  test::writeBytes((d / "odd-names.json").string(), R"({"objs": ["per\"son", "ch>air\\\n"], "attrs": [], "rels": ["on", "near"]})");
  test::writeBytes((d / "s.json").string(), R"({"predicates": ["on", "near"], "images": [{"id": "a b>c", "objects": 2, "scores": [[1, 2], [3, 4]]}]})");
  const auto r = test::ogsgg("inspect --ontology " + test::repoPath("ontologies/teresa.owl") + " --test " + (d / "odd.json").string() +
                             " --image 'a b>c' --scores " + (d / "s.json").string() + " -o " + (d / "out").string());
  ASSERT_EQ(r.code, 0) << r.out;
  // A model cannot see classes its vectors lack: the message escapes the newline in the name.
  const auto m = test::ogsgg("inspect --ontology " + test::repoPath("ontologies/teresa.owl") + " --test " + (d / "odd.json").string() +
                             " --image 'a b>c' --model " + kModel + " -o " + (d / "out2").string());
  EXPECT_EQ(m.code, 1);
  EXPECT_THAT(m.out, HasSubstr("image a b>c: the word vectors have no vector for the class(es) per\"son, ch>air\\\\n"));
  auto ttl = RdfGraph::parseFile((d / "out/ogsgg.ttl").string());
  EXPECT_TRUE(ttl) << (ttl ? "" : ttl.error().what()) << "\n" << test::slurp((d / "out/ogsgg.ttl").string());
  fs::remove_all(d);
}

TEST(InspectCli, ClearErrors) {
  const fs::path d = scratch("errors");
  auto r = test::ogsgg(kCommon + "-o " + d.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("give --model, --scores or --predictions"));
  r = test::ogsgg("inspect --ontology " + test::repoPath("ontologies/teresa.owl") + " --test " + test::repoPath("sample_data/teresa-like/teresa-like.json") +
                  " --image nope --model " + kModel + " -o " + d.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("teresa-like.json: has no image with the id nope"));
  test::writeBytes((d / "s.json").string(), R"({"predicates": ["on"], "images": [{"id": "1", "objects": 2, "scores": [[1], [2]]}]})");
  r = test::ogsgg(kCommon + "--scores " + (d / "s.json").string() + " -o " + d.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("s.json: the scores have no column for the predicate"));
  r = test::ogsgg(kCommon + "--model " + kModel + " --post everything -o " + d.string());
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("everything"));
  // A drawing of thousands of triplets is refused at once (Graphviz ran past a minute on --K 5000; issue 28).
  for (const char* K : {"5000", "2147483647"}) {
    r = test::ogsgg("inspect --ontology " + test::repoPath("ontologies/teresa.owl") + " --test " +
                    test::repoPath("sample_data/teresa-like/teresa-like.json") + " --image 7 --K " + K + " --k 8 --model " + kModel + " -o " + d.string());
    EXPECT_EQ(r.code, 1);
    EXPECT_THAT(r.out, HasSubstr(std::string("--K ") + K + ": at most 500 triplets are drawn"));
  }
  fs::remove_all(d);
}

}  // namespace
}  // namespace ogsgg

namespace ogsgg {
namespace {

// Issue 30: a model's own output drawn on its own boxes (tests/data/scenes/kitchen-sgb: person, chair 1, chair 2;
// chair 1 → person 0.95, person → chair 2 0.93, person → chair 1 0.90 for "sitting on").
TEST(InspectCli, PredictionsAreDrawnOnTheModelsBoxes) {
  const std::string dir = test::scratchDir("inspect-predictions");
  const std::string testSet = test::repoPath("tests/data/scenes/kitchen-sgb/test.json");  // person 1 sitting on chair 1
  const test::CliRun r = test::ogsgg("inspect --ontology " + test::repoPath("ontologies/teresa.owl") + " --test " + testSet + " --predictions " +
                                     test::repoPath("tests/data/scenes/kitchen-sgb/custom_prediction.json") + " --image a --post constraints --K 3 -o " +
                                     dir + "/out");
  ASSERT_EQ(r.code, 0) << r.out;
  // Pruned by C: chair 1 sitting on person, and the three pairs' "holding" scores (0, but scores): a chair holds
  // nothing, and a person holds no chair.
  EXPECT_THAT(r.out, ::testing::HasSubstr("3 baseline and 2 OG-SGG triplets, 4 pruned"));
  std::string pruned, captionsText;
  ASSERT_TRUE(readFile(dir + "/out/pruned.md", pruned));
  EXPECT_THAT(pruned, ::testing::HasSubstr("chair 1 sitting on person 1"));
  EXPECT_THAT(pruned, ::testing::HasSubstr("the domain of sitting on is person"));
  ASSERT_TRUE(readFile(dir + "/out/captions.txt", captionsText));
  // The same output under the model's names (human, seat, sits on), through the maps: the same graphs and files.
  const std::string map = test::repoPath("tests/data/scenes/kitchen-sgb/renamed-map.toml");
  const test::CliRun mapped = test::ogsgg("inspect --ontology " + test::repoPath("ontologies/teresa.owl") + " --test " + testSet + " --predictions " +
                                          test::repoPath("tests/data/scenes/kitchen-sgb/custom_prediction.json") + " --prediction-info " +
                                          test::repoPath("tests/data/scenes/kitchen-sgb/renamed_data_info.json") + " --predicate-map " + map +
                                          " --class-map " + map + " --image a --post constraints --K 3 -o " + dir + "/mapped");
  ASSERT_EQ(mapped.code, 0) << mapped.out;
  EXPECT_THAT(mapped.out, ::testing::HasSubstr("3 baseline and 2 OG-SGG triplets, 4 pruned"));
  EXPECT_THAT(mapped.out, ::testing::HasSubstr("the model's predicates flies over are not the test set's"));
  for (const char* name : {"pruned.md", "captions.txt", "ogsgg.dot", "baseline.dot"}) {
    std::string a, b;
    ASSERT_TRUE(readFile(dir + "/out/" + name, a)) << name;
    ASSERT_TRUE(readFile(dir + "/mapped/" + name, b)) << name;
    EXPECT_EQ(a, b) << name;
  }
}

}  // namespace
}  // namespace ogsgg
