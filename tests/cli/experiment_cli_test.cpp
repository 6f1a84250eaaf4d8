// `ogsgg experiment --synth 500`: the whole report, its structure, and every number finite and in
// [0, 100] (the values are measured, not asserted).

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
                                     test::repoPath("resources/maps/synth-teresa.toml") + " --test " +
                                     test::repoPath("sample_data/teresa-like/teresa-like.json") + " --epochs 3 --out " + dir + "/report");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string out = dir + "/report/";
  const std::string md = slurp(out + "results.md");
  for (const char* section : {"## Datasets (as the paper's Table 2", "## Predicate detection (as the paper's Table 3)", "## What the numbers show",
                              "CPU-sized mask branch", "Run time:"})
    EXPECT_THAT(md, HasSubstr(section));
  for (const char* arch : {"simple-semantic", "simple-semantic-positional"})
    for (const char* variant : {"unmodified", "filtered", "filtered+augmented"})
      for (const char* level : {"none", "constraints", "axioms"})
        EXPECT_THAT(md, HasSubstr(std::string("| ") + arch + " / " + variant + " | " + level + " |"));
  // Every number of every row: 2 networks × 3 training sets × 3 post levels × k ∈ {1, P} × K ∈ {20, 50, 100}.
  std::ifstream csv(out + "results.csv");
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "seed,variant,post,k,K,R,mR,zR");
  int rows = 0;
  while (std::getline(csv, line)) {
    ++rows;
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 8u) << line;
    for (size_t i = 5; i < 8; ++i) {
      const double v = std::stod(f[i]);
      EXPECT_TRUE(std::isfinite(v) && v >= 0 && v <= 100) << line;
    }
  }
  EXPECT_EQ(rows, 2 * 3 * 3 * 2 * 3);
  EXPECT_THAT(slurp(out + "results.json"), HasSubstr("\"variant\""));
  for (const char* f : {"stats.md", "qualitative.md", "loss-simple-semantic-filtered+augmented-seed1.png", "loss-simple-semantic-positional-unmodified-seed1.csv"})
    EXPECT_TRUE(std::filesystem::exists(out + f)) << f;
  // The qualitative page's graphs exist and are SVG.
  const std::string q = slurp(out + "qualitative.md");
  const size_t at = q.find("graphs/");
  ASSERT_NE(at, std::string::npos);
  const std::string svg = q.substr(at, q.find(')', at) - at);
  EXPECT_THAT(slurp(out + svg), HasSubstr("<svg"));
}

}  // namespace
}  // namespace ogsgg
