// `ogsgg synth --noise` and `ogsgg review` as a user runs them: known errors put in, the queue written in each form,
// scored against the manifest; and what is wrong in the arguments named.

#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/util/atomic_file.h"
#include "core/util/text.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

TEST(ReviewCli, NoisySynthReviewedAgainstItsManifest) {
  const std::string dir = test::scratchDir("cli-review");
  const test::CliRun synth = test::ogsgg("synth --profile teresa-like --images 40 --seed 3 --out " + dir +
                                         " --noise wrong=0.1,reversed=0.05,missing=0.2,duplicate=0.02 --noise-manifest " + dir + "/manifest.json");
  ASSERT_EQ(synth.code, 0) << synth.out;
  EXPECT_THAT(synth.out, ::testing::ContainsRegex("noise: [0-9]+ wrong predicates, [0-9]+ reversed, [0-9]+ dropped, [0-9]+ duplicate boxes"));
  std::string manifestText;
  ASSERT_TRUE(readFile(dir + "/manifest.json", manifestText));
  const nlohmann::json manifest = nlohmann::json::parse(manifestText);
  ASSERT_GT(manifest["counts"]["wrong-predicate"].get<int>(), 0);
  const std::string base = "review --ontology " + test::repoPath("ontologies/teresa.owl") + " --dataset " + dir + "/teresa-like.json --model " +
                           test::repoPath("resources/models/embedded.safetensors");
  const test::CliRun r = test::ogsgg(base + " --manifest " + dir + "/manifest.json -o " + dir + "/review.json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("## Against the manifest"));
  EXPECT_THAT(r.out, ::testing::ContainsRegex("\\| duplicate-box \\| [0-9]+ \\| [0-9]+ \\| [0-9]+ \\| 1.000 \\|"));  // exact copies: all found first
  std::string text;
  ASSERT_TRUE(readFile(dir + "/review.json", text));
  const nlohmann::json review = nlohmann::json::parse(text);
  EXPECT_EQ(review["images"].size(), 40u);
  ASSERT_FALSE(review["findings"].empty());
  double last = 2;
  for (const auto& f : review["findings"]) {
    const double s = f["score"].get<double>();
    EXPECT_GE(s, 0);
    EXPECT_LE(s, last);  // best first
    last = s;
    EXPECT_FALSE(f["evidence"].get<std::string>().empty());
  }
  for (const char* ext : {"csv", "md"}) {
    const test::CliRun other = test::ogsgg(base + " -o " + dir + "/review." + ext);
    ASSERT_EQ(other.code, 0) << other.out;
    std::string written;
    ASSERT_TRUE(readFile(dir + "/review." + ext, written));
    EXPECT_THAT(written, HasSubstr(std::string(ext) == "csv" ? "rank,kind,image,score" : "# Review: "));
  }
}

TEST(ReviewCli, DismissedFindingsAreLeftOut) {
  const std::string dir = test::scratchDir("cli-review-dismissed");
  ASSERT_EQ(test::ogsgg("synth --profile teresa-like --images 20 --seed 4 --out " + dir + " --noise wrong=0.1,duplicate=0.05 --noise-manifest " + dir + "/m.json").code, 0);
  const std::string base = "review --ontology " + test::repoPath("ontologies/teresa.owl") + " --dataset " + dir + "/teresa-like.json --model " +
                           test::repoPath("resources/models/embedded.safetensors");
  ASSERT_EQ(test::ogsgg(base + " -o " + dir + "/all.json").code, 0);
  std::string text;
  ASSERT_TRUE(readFile(dir + "/all.json", text));
  const nlohmann::json all = nlohmann::json::parse(text);
  ASSERT_GE(all["findings"].size(), 3u);
  // Dismiss the first and the third finding, as the studio writes them beside the dataset.
  nlohmann::json dismissed = nlohmann::json::array();
  for (size_t i : {0u, 2u}) {
    const nlohmann::json& f = all["findings"][i];
    nlohmann::json e{{"image", f["image"]}, {"kind", f["kind"]}, {"objects", f["objects"]}};
    if (f.contains("triplet")) e["triplet"] = f["triplet"];
    if (f["kind"] == "violation") e["axiom"] = f["evidence"].get<std::string>().substr(0, f["evidence"].get<std::string>().find(": "));
    dismissed.push_back(e);
  }
  const std::string file = dir + "/teresa-like.json.dismissed.json";
  ASSERT_TRUE(writeFileAtomic(file, nlohmann::json{{"format", "ogsgg-dismissed-findings"}, {"version", 1}, {"dismissed", dismissed}}.dump()));
  const test::CliRun r = test::ogsgg(base + " --dismissed " + file + " -o " + dir + "/left.json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("(2 dismissed left out)"));
  ASSERT_TRUE(readFile(dir + "/left.json", text));
  const nlohmann::json left = nlohmann::json::parse(text);
  ASSERT_EQ(left["findings"].size(), all["findings"].size() - 2);
  EXPECT_EQ(left["findings"][0], all["findings"][1]);
  EXPECT_EQ(left["findings"][1], all["findings"][3]);
  // A file that is not one is named, with what is wrong.
  ASSERT_TRUE(writeFileAtomic(dir + "/bad.json", R"({"format": "ogsgg-dismissed-findings", "version": 1, "dismissed": [{"image": "1", "kind": "typo"}]})"));
  const test::CliRun bad = test::ogsgg(base + " --dismissed " + dir + "/bad.json");
  EXPECT_NE(bad.code, 0);
  EXPECT_THAT(bad.out, HasSubstr("bad.json"));
  EXPECT_THAT(bad.out, HasSubstr("dismissed[0].kind"));
}

TEST(RankCli, APoolRankedByEachPolicy) {
  const std::string dir = test::scratchDir("cli-rank");
  ASSERT_EQ(test::ogsgg("synth --profile teresa-like --images 30 --seed 8 --out " + dir + "/pool").code, 0);
  ASSERT_EQ(test::ogsgg("synth --profile teresa-like --images 5 --seed 9 --out " + dir + "/ann").code, 0);
  const std::string base = "rank --ontology " + test::repoPath("ontologies/teresa.owl") + " --pool " + dir + "/pool/teresa-like.json --annotated " +
                           dir + "/ann/teresa-like.json --model " + test::repoPath("resources/models/embedded.safetensors");
  std::set<std::string> firsts;
  for (const char* policy : {"uncertainty", "entropy", "coverage", "disagreement", "combined", "random"}) {
    const test::CliRun r = test::ogsgg(base + " --policy " + policy + " -n 7 -o " + dir + "/" + policy + ".txt");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_THAT(r.out, HasSubstr(std::string("ranked 30 images by ") + policy));
    std::string text;
    ASSERT_TRUE(readFile(dir + "/" + policy + ".txt", text));
    const std::vector<std::string> ids = nameLines(text);
    ASSERT_EQ(ids.size(), 7u);
    EXPECT_EQ(std::set<std::string>(ids.begin(), ids.end()).size(), 7u);
    firsts.insert(text);
  }
  EXPECT_GT(firsts.size(), 3u);  // the policies choose differently
  const test::CliRun csv = test::ogsgg(base + " --policy combined -o " + dir + "/all.csv");
  ASSERT_EQ(csv.code, 0) << csv.out;
  std::string text;
  ASSERT_TRUE(readFile(dir + "/all.csv", text));
  EXPECT_EQ(nameLines(text).size(), 31u);
  const test::CliRun both = test::ogsgg(base + " --scores x.zip");
  EXPECT_NE(both.code, 0);
  EXPECT_THAT(both.out, HasSubstr("give --model or --scores (one of them)"));
}

TEST(ReviewCli, ClearErrors) {
  const std::string dir = test::scratchDir("cli-review-errors");
  test::CliRun r = test::ogsgg("synth --profile teresa-like --images 2 --out " + dir + " --noise wrong=0.1");
  EXPECT_NE(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("--noise needs --noise-manifest"));
  r = test::ogsgg("synth --profile teresa-like --images 2 --out " + dir + " --noise wrong=2 --noise-manifest " + dir + "/m.json");
  EXPECT_NE(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("wrong=2 is not a rate from 0 to 1"));
  r = test::ogsgg("synth --profile vg-like --images 2 --out " + dir + " --noise wrong=0.1 --noise-manifest " + dir + "/m.json");
  EXPECT_NE(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("give --ontology"));
  const std::string sample = test::repoPath("sample_data/teresa-like/teresa-like.json");
  r = test::ogsgg("review --ontology " + test::repoPath("ontologies/teresa.owl") + " --dataset " + sample + " --model a.safetensors --scores b.zip");
  EXPECT_NE(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("give --model or --scores, not both"));
  r = test::ogsgg("review --ontology " + test::repoPath("ontologies/teresa.owl") + " --dataset " + sample + " --manifest " + dir + "/none.json");
  EXPECT_NE(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("none.json"));
  // Without a model the review still runs: violations, expected relations, duplicates (the sample has none of them).
  r = test::ogsgg("review --ontology " + test::repoPath("ontologies/teresa.owl") + " --dataset " + sample);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("# Review: 0 findings in 25 images (no model"));
}

}  // namespace
}  // namespace ogsgg
