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

// A test set handed to Label Studio with --ontology: its labelling config offers every class and predicate of the
// ontology (teresa.owl: 18 classes, 8 predicates), the dataset's own first, and the annotations read back unchanged.
TEST(DatasetCli, LabelStudioConfigListsTheOntologysNames) {
  const std::string dir = test::scratchDir("cli-label-studio-config");
  const std::string check = test::repoPath("tests/data/scenes/teresa-check.json");
  const CliRun r = ogsgg("dataset convert " + check + " --ontology " + kTeresa + " --to label-studio -o " + dir + "/ls.json");
  ASSERT_EQ(r.code, 0) << r.out;
  auto before = readDataset(check);
  ASSERT_TRUE(before);
  EXPECT_THAT(r.out, HasSubstr(std::to_string(18 - before->classes.size() + 8 - before->predicates.size()) + " of its class and predicate names added"));
  std::string config;
  ASSERT_TRUE(readFile(dir + "/ls-config.xml", config));
  size_t labels = 0, relations = 0;
  for (size_t at = 0; (at = config.find("<Label value=", at)) != std::string::npos; ++at) ++labels;
  for (size_t at = 0; (at = config.find("<Relation value=", at)) != std::string::npos; ++at) ++relations;
  EXPECT_EQ(labels, 18u) << config;
  EXPECT_EQ(relations, 8u) << config;
  for (const char* name : {"walking frame", "grabbable object", "whiteboard", "sitting at", "below"})
    EXPECT_THAT(config, HasSubstr(std::string("value=\"") + name + "\"")) << name;
  EXPECT_LT(config.find("value=\"" + before->classes.name(0) + "\""), config.find("value=\"walking frame\""));
  auto back = readDataset(dir + "/ls.json");
  ASSERT_TRUE(back) << back.error().what();
  ASSERT_EQ(back->images.size(), before->images.size());
  for (size_t i = 0; i < back->images.size(); ++i) {
    ASSERT_EQ(back->images[i].triplets.size(), before->images[i].triplets.size());
    for (size_t t = 0; t < back->images[i].triplets.size(); ++t) {
      const Triplet &a = before->images[i].triplets[t], &b = back->images[i].triplets[t];
      EXPECT_EQ(back->predicates.name(b.p), before->predicates.name(a.p));
      EXPECT_EQ(back->classes.name(back->images[i].objects[static_cast<size_t>(b.s)].cls),
                before->classes.name(before->images[i].objects[static_cast<size_t>(a.s)].cls));
    }
  }
  // A bad ontology is named.
  const CliRun bad = ogsgg("dataset convert " + check + " --ontology " + dir + "/missing.owl --to label-studio -o " + dir + "/x.json");
  EXPECT_NE(bad.code, 0);
  EXPECT_THAT(bad.out, HasSubstr("missing.owl"));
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
