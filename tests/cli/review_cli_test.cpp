// `ogsgg synth --noise` and `ogsgg review` as a user runs them: known errors put in, the queue written in each form,
// scored against the manifest; and what is wrong in the arguments named.

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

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
