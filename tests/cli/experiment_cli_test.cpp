// `ogsgg experiment --synth 500`: the whole report, its structure, and every number finite and in
// [0, 100] (the values are measured, not asserted); VRD-RANS on rendered source and test images.

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/cli_run.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ExperimentCli, SynthFiveHundredWritesTheWholeReport) {
  const std::string dir = test::scratchDir("experiment");
  const test::CliRun r = test::ogsgg("experiment --synth 500 --ontology " + test::repoPath("ontologies/teresa.owl") + " --predicate-map " +
                                     test::repoPath("resources/maps/vg-teresa.toml") + " --bootstrap 1000 --test " +
                                     test::repoPath("sample_data/teresa-like/teresa-like.json") + " --epochs 3 --out " + dir + "/report");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string out = dir + "/report/";
  const std::string md = slurp(out + "results.md");
  for (const char* section : {"## Datasets (as the paper's Table 2", "## Predicate detection (as the paper's Table 3)", "## What the numbers show",
                              "## Which differences are real (paired bootstrap over the 25 test images)", "resamples the test images 1000 times",
                              "## Implied triplets: counted towards K or free", "CPU-sized mask branch", "Run time:", "synthetic vg-like world"})
    EXPECT_THAT(md, HasSubstr(section));
  for (const char* arch : {"simple-semantic", "simple-semantic-positional"}) {
    for (const char* variant : {"unmodified", "filtered", "filtered+augmented"})
      for (const char* level : {"none", "constraints", "axioms (implied counted)", "axioms (implied free)"})
        EXPECT_THAT(md, HasSubstr(std::string("| ") + arch + " / " + variant + " | " + level + " |"));
    for (const char* contrast : {"constraints vs none (unmodified)", "filtered + augmented vs unmodified (no post)",
                                 "OG-SGG (filtered + augmented, constraints) vs baseline (unmodified, none)"})
      EXPECT_THAT(md, HasSubstr(std::string("| ") + arch + " | " + contrast + " | "));
  }
  // Every number of every row: 2 networks × 3 training sets × 4 rows (3 levels, axioms twice) × k ∈ {1, P} × K ∈ {20, 50, 100}.
  std::ifstream csv(out + "results.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "seed,variant,post,implied,k,K,R,mR,zR");
  int rows = 0, free = 0;
  while (std::getline(csv, line)) {
    ++rows;
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 9u) << line;
    EXPECT_EQ(f[3].empty(), f[2] != "axioms") << line;
    free += f[3] == "free";
    for (size_t i = 6; i < 9; ++i) {
      const double v = std::stod(f[i]);
      EXPECT_TRUE(std::isfinite(v) && v >= 0 && v <= 100) << line;
    }
  }
  EXPECT_EQ(rows, 2 * 3 * 4 * 2 * 3);
  EXPECT_EQ(free, 2 * 3 * 2 * 3);
  const std::string json = slurp(out + "results.json");
  EXPECT_THAT(json, HasSubstr("\"variant\""));
  EXPECT_THAT(json, HasSubstr("\"excludes_zero\""));
  for (const char* f : {"stats.md", "qualitative.md", "loss-simple-semantic-filtered+augmented-seed1.png", "loss-simple-semantic-positional-unmodified-seed1.csv"})
    EXPECT_TRUE(std::filesystem::exists(out + f)) << f;
  // The qualitative page's graphs exist and are SVG.
  const std::string q = slurp(out + "qualitative.md");
  const size_t at = q.find("graphs/");
  ASSERT_NE(at, std::string::npos);
  const std::string svg = q.substr(at, q.find(')', at) - at);
  EXPECT_THAT(slurp(out + svg), HasSubstr("<svg"));
}

TEST(ExperimentCli, VrdRansTrainsOnRenderedImagesOfASyntheticTestSet) {
  const std::string dir = test::scratchDir("experiment-vrd");
  const test::CliRun r = test::ogsgg("experiment --synth 60 --test-synth 12 --arch vrd-rans --epochs 1 --implied none --bootstrap 50 --ontology " +
                                     test::repoPath("ontologies/teresa.owl") + " --predicate-map " + test::repoPath("resources/maps/vg-teresa.toml") +
                                     " --out " + dir + "/report");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string out = dir + "/report/";
  for (const char* f : {"test/teresa-like.json", "test/images/12.png", "source-seed1/images/60.png", "loss-vrd-rans-filtered-seed1.csv"})
    EXPECT_TRUE(std::filesystem::exists(out + f)) << f;
  EXPECT_FALSE(std::filesystem::exists(out + "test/images/13.png"));
  const std::string md = slurp(out + "results.md");
  EXPECT_THAT(md, HasSubstr("teresa-like, 12 images of seed 1000"));
  EXPECT_THAT(md, HasSubstr("| vrd-rans / filtered+augmented | axioms (no implied) |"));
  EXPECT_THAT(md, HasSubstr("| vrd-rans / unmodified | axioms (implied free) |"));
  // A second test set and a source profile that does not exist are refused before any work.
  const test::CliRun both = test::ogsgg("experiment --synth 60 --test-synth 12 --test x.json --ontology " + test::repoPath("ontologies/teresa.owl") +
                                        " --predicate-map " + test::repoPath("resources/maps/vg-teresa.toml") + " --out " + dir + "/x");
  EXPECT_NE(both.code, 0);
  EXPECT_THAT(both.out, HasSubstr("a test set or a number of synthetic test images (one of them)"));
}

}  // namespace
}  // namespace ogsgg

namespace ogsgg {
namespace {

// Issue 29: the experiment under both semantics. teresa.owl has no class restriction and no chain, so the two runs
// (seeded, one thread) give the same numbers; the report says which semantics it used.
TEST(ExperimentCli, BothSemanticsGiveTheSameTableOnTeresa) {
  const std::string dir = test::scratchDir("experiment-semantics");
  std::string csv[2];
  for (int i = 0; i < 2; ++i) {
    const std::string semantics = i == 0 ? "restrictions" : "paper";
    const test::CliRun r = test::ogsgg("experiment --synth 120 --arch simple-semantic --epochs 1 --threads 1 --bootstrap 50 --semantics " +
                                       semantics + " --ontology " + test::repoPath("ontologies/teresa.owl") + " --predicate-map " +
                                       test::repoPath("resources/maps/vg-teresa.toml") + " --test " +
                                       test::repoPath("sample_data/teresa-like/teresa-like.json") + " --out " + dir + "/" + semantics);
    ASSERT_EQ(r.code, 0) << r.out;
    csv[i] = slurp(dir + "/" + semantics + "/results.csv");
    EXPECT_THAT(slurp(dir + "/" + semantics + "/results.md"), HasSubstr("Semantics: " + semantics));
  }
  EXPECT_FALSE(csv[0].empty());
  EXPECT_EQ(csv[0], csv[1]);
}

}  // namespace
}  // namespace ogsgg
