// `ogsgg dataset` as a user runs it, on tests/data/scenes/vg-mini.json (VG predicate names).

#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/scene/formats/dataset_format.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/util/text.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

using test::CliRun;
using test::ogsgg;

const std::string kVg = test::repoPath("tests/data/scenes/vg-mini.json");
const std::string kTeresa = test::repoPath("ontologies/teresa.owl");
const std::string kMap = test::repoPath("tests/data/scenes/teresa-map.toml");

TEST(DatasetCli, ConvertToTeresaAndBack) {
  const std::string dir = test::scratchDir("cli-convert");
  CliRun r = ogsgg("dataset convert " + kVg + " -o " + dir + "/teresa --to teresa");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/teresa/relations.txt"));
  r = ogsgg("dataset convert " + dir + "/teresa -o " + dir + "/back.json.xz");
  ASSERT_EQ(r.code, 0) << r.out;
  auto back = readDataset(dir + "/back.json.xz");
  ASSERT_TRUE(back) << back.error().what();
  EXPECT_EQ(back->images.size(), 4u);
}

TEST(DatasetCli, FilterMapsAndDrops) {
  const std::string dir = test::scratchDir("cli-filter");
  const CliRun r = ogsgg("dataset filter " + kVg + " --ontology " + kTeresa + " --predicate-map " + kMap + " -o " + dir + "/f.json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("is listed under sitting at and sitting on"));
  EXPECT_THAT(r.out, HasSubstr("12 triplets in, 9 out; 1 images left without triplets dropped"));
  auto ds = readDataset(dir + "/f.json");
  ASSERT_TRUE(ds) << ds.error().what();
  EXPECT_EQ(ds->images.size(), 3u);  // 103 had only wearing/has
  EXPECT_EQ(ds->predicates.size(), 8);
}

TEST(DatasetCli, PrepareWritesTheSplitsNamesAndReport) {
  const std::string dir = test::scratchDir("cli-prepare");
  const CliRun r = ogsgg("dataset prepare " + kVg + " --ontology " + kTeresa + " --predicate-map " + kMap + " --ratio 0.34 -o " + dir +
                         "/vgteresa");
  ASSERT_EQ(r.code, 0) << r.out;
  for (const char* f : {"/vgteresa-train.json.xz", "/vgteresa-val.json.xz", "/vgteresa-names.json", "/vgteresa-report.md"})
    EXPECT_TRUE(std::filesystem::exists(dir + f)) << f;
  EXPECT_THAT(r.out, HasSubstr("Number of images"));
  std::string report;
  ASSERT_TRUE(readFile(dir + "/vgteresa-report.md", report));
  EXPECT_THAT(report, HasSubstr("F.+Aug."));
  EXPECT_THAT(report, HasSubstr("| wearing | 0 | 2 |"));
  auto train = readDataset(dir + "/vgteresa-train.json.xz");
  auto val = readDataset(dir + "/vgteresa-val.json.xz");
  ASSERT_TRUE(train && val);
  EXPECT_EQ(train->images.size() + val->images.size(), 3u);
  EXPECT_GE(val->images.size(), 1u);
  const CliRun stats = ogsgg("dataset stats " + dir + "/vgteresa-train.json.xz " + dir + "/vgteresa-val.json.xz");
  ASSERT_EQ(stats.code, 0) << stats.out;
  EXPECT_THAT(stats.out, HasSubstr("vgteresa-train.json.xz"));
}

TEST(DatasetCli, AugmentAndSplit) {
  const std::string dir = test::scratchDir("cli-augment");
  CliRun r = ogsgg("dataset filter " + kVg + " --ontology " + kTeresa + " --predicate-map " + kMap + " -o " + dir + "/f.json");
  ASSERT_EQ(r.code, 0) << r.out;
  r = ogsgg("dataset augment " + dir + "/f.json --ontology " + kTeresa + " -o " + dir + "/a.json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("added: inverse"));
  r = ogsgg("dataset split " + dir + "/a.json --ratio 0.5 -o " + dir + "/s");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/s-val.json.xz"));
}

TEST(DatasetCli, Errors) {
  CliRun r = ogsgg("dataset prepare " + kVg + " --ontology " + kTeresa + " -o /tmp/x");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("--predicate-map is required"));
  r = ogsgg("dataset convert /nonexistent/x.json -o /tmp/y.json");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("ogsgg: /nonexistent/x.json: no such file or folder"));
  r = ogsgg("dataset filter " + kVg + " --with-classes sofa -o /tmp/y.json");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("not classes of the dataset: \"sofa\""));
  r = ogsgg("dataset filter " + kVg + " --tag indoors -o /tmp/y.json");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("--tag must be NAME=VALUE"));
}

}  // namespace
}  // namespace ogsgg
