// The `ogsgg` executable as a user runs it: output, files written, exit codes and messages.

#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/scene/formats/ogsgg_json.h"
#include "core/util/text.h"
#include "core/util/xz.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

using test::CliRun;
using test::ogsgg;

const std::string kTeresa = test::repoPath("ontologies/teresa.owl");

TEST(Cli, InfoListsClassesPredicatesAndAxioms) {
  const CliRun r = ogsgg("ontology info " + kTeresa);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("Classes (18):"));
  EXPECT_THAT(r.out, HasSubstr("\n  furniture\n    appliance\n"));
  EXPECT_THAT(r.out, HasSubstr("Predicates (8):"));
  EXPECT_THAT(r.out, HasSubstr("  sitting on\n    characteristics: functional, inverse functional\n    domain: person\n    range: chair\n"));
  EXPECT_THAT(r.out, HasSubstr("inverse of: on top of"));
}

TEST(Cli, ConstraintsAsJsonNpyAndNpyXz) {
  const std::string dir = test::scratchDir("cli-constraints");
  CliRun r = ogsgg("ontology constraints " + kTeresa + " --classes leaves -o " + dir + "/c.json");
  ASSERT_EQ(r.code, 0) << r.out;
  std::string json;
  ASSERT_TRUE(readFile(dir + "/c.json", json));
  EXPECT_THAT(json, HasSubstr("\"classes\""));
  EXPECT_EQ(json.find("\"furniture\""), std::string::npos);  // not a leaf

  r = ogsgg("ontology constraints " + kTeresa + " -o " + dir + "/c.npy");
  ASSERT_EQ(r.code, 0) << r.out;
  std::string npy;
  ASSERT_TRUE(readFile(dir + "/c.npy", npy));
  EXPECT_THAT(npy.substr(0, 128), HasSubstr("'shape': (18, 18, 8)"));

  r = ogsgg("ontology constraints " + kTeresa + " -o " + dir + "/c.npy.xz");
  ASSERT_EQ(r.code, 0) << r.out;
  std::string packed;
  ASSERT_TRUE(readFile(dir + "/c.npy.xz", packed));
  auto plain = decompressXz(packed);
  ASSERT_TRUE(plain);
  EXPECT_EQ(*plain, npy);

  std::ofstream(dir + "/names.txt") << "person\nchair\n\ncup\n";
  r = ogsgg("ontology constraints " + kTeresa + " --classes " + dir + "/names.txt");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("\"classes\": [\n  \"person\",\n  \"chair\",\n  \"cup\"\n ]"));
}

TEST(Cli, CheckReportsViolationsPerImage) {
  const CliRun r = ogsgg("ontology check " + kTeresa + " " + test::repoPath("tests/data/scenes/teresa-check.json"));
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("image 2: domain: cup 1 sitting on chair 1: the domain of sitting on is person"));
  EXPECT_THAT(r.out, HasSubstr("1 violation in 1 image"));
}

TEST(Cli, ClosureWritesTheAugmentedDataset) {
  const std::string dir = test::scratchDir("cli-closure");
  const CliRun r = ogsgg("ontology closure " + kTeresa + " " + test::repoPath("tests/data/scenes/teresa-check.json") + " -o " + dir +
                      "/closed.json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("4 asserted triplets, 1 implied added"));  // chair next to table -> table next to chair
  auto ds = readOgsggJson(dir + "/closed.json", dir + "/closed-names.json");
  ASSERT_TRUE(ds) << ds.error().what();
  EXPECT_TRUE(ds->images[0].hasTriplet({2, 2, 1}));
}

TEST(Cli, ImportsFollowedNoneAndStrict) {
  const std::string top = test::repoPath("tests/data/ontology/modular/top.ttl");
  CliRun r = ogsgg("ontology info " + top);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("<http://example.org/modular/middle>  loaded: "));
  EXPECT_THAT(r.out, HasSubstr("<http://example.org/nowhere/missing.owl>  unresolved"));
  EXPECT_THAT(r.out, HasSubstr("chair  [from core.ttl]"));
  r = ogsgg("ontology constraints " + top + " --classes all-loaded");
  ASSERT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("\"agent\""));
  r = ogsgg("ontology constraints " + top);
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(r.out.find("\"agent\""), std::string::npos);  // the main file's own classes only
  EXPECT_THAT(r.out, HasSubstr("\"mug\",\n   \"on top of\",\n   \"desk\""));
  r = ogsgg("ontology constraints " + top + " --imports none");
  ASSERT_EQ(r.code, 0);
  EXPECT_EQ(r.out.find("\"on top of\""), std::string::npos);
  r = ogsgg("ontology info " + top + " --strict-imports");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("missing.owl> could not be resolved offline"));
}

TEST(Cli, UserErrorsExitOneWithAMessage) {
  CliRun r = ogsgg("ontology info /nonexistent.owl");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("ogsgg: /nonexistent.owl: no such file"));
  r = ogsgg("ontology constraints " + kTeresa + " -o out.csv");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("unknown output type"));
  r = ogsgg("ontology frobnicate");
  EXPECT_EQ(r.code, 1);
  r = ogsgg("ontology check " + kTeresa + " /nonexistent/scene.json");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("no such file"));
  r = ogsgg("--version");
  EXPECT_EQ(r.code, 0);
}

}  // namespace
}  // namespace ogsgg
