// The `ogsgg` executable as a user runs it: output, files written, exit codes and messages.

#include <fstream>
#include <sstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "app/cli/command_list.h"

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
  // The array's axes beside it, labels and IRIs (issue 29: two classes may share a label).
  std::string names;
  ASSERT_TRUE(readFile(dir + "/c-names.json", names));
  EXPECT_THAT(names, HasSubstr("\"class_iris\": [\"http"));
  EXPECT_THAT(names, HasSubstr("\"predicate_iris\": [\"http"));
  EXPECT_THAT(json, HasSubstr("\"class_iris\""));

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
  EXPECT_THAT(r.out, HasSubstr("{\"classes\": [\"person\", \"chair\", \"cup\"],\n"));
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
  EXPECT_THAT(r.out, HasSubstr("[\"mug\", \"on top of\", \"desk\"]"));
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

TEST(Cli, EveryCommandOfTheHelpLoads) {
  const CliRun help = ogsgg("--help");
  ASSERT_EQ(help.code, 0) << help.out;
  for (const cli::Command& c : cli::kCommands) {
    const char* command = c.name;
    EXPECT_THAT(help.out, HasSubstr("\n  " + std::string(command) + " ")) << command;
    EXPECT_THAT(help.out, HasSubstr(c.summary)) << command;
    const CliRun r = ogsgg(std::string(command) + " --help");
#ifdef OGSGG_WITH_TORCH
    EXPECT_EQ(r.code, 0) << command << ": " << r.out;
    EXPECT_THAT(r.out, HasSubstr("ogsgg " + std::string(command))) << r.out;
#else
    if (std::string(command) == "train" || std::string(command) == "experiment") {
      EXPECT_EQ(r.code, 1) << r.out;
      EXPECT_THAT(r.out, HasSubstr("needs the LibTorch training engine, and this build has none"));
      EXPECT_THAT(r.out, HasSubstr("apt-get install libtorch-dev"));
    } else {
      EXPECT_EQ(r.code, 0) << command << ": " << r.out;
    }
#endif
  }
  CliRun r = ogsgg("");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("a command is required"));
  r = ogsgg("frobnicate");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("unknown command \"frobnicate\""));
  r = ogsgg("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("ogsgg 0.1.0"));
}

// What the dynamic loader maps for a file: `ldd` as a user would run it.
std::string ldd(const std::string& file) {
  FILE* pipe = popen(("ldd '" + file + "' 2>&1").c_str(), "r");
  std::string out;
  if (!pipe) return out;
  char buf[4096];
  size_t n;
  while ((n = fread(buf, 1, sizeof buf, pipe)) > 0) out.append(buf, n);
  pclose(pipe);
  return out;
}

TEST(Cli, CommandsLoadOnlyTheLibrariesTheyUse) {
  const std::string launcher = ldd(OGSGG_CLI);
  ASSERT_THAT(launcher, HasSubstr("libc.so"));
  for (const char* heavy : {"libtorch", "libc10", "libopencv", "libraptor2", "libhdf5", "libQt6"})
    EXPECT_EQ(launcher.find(heavy), std::string::npos) << heavy << " in\n" << launcher;
  const std::string ontology = ldd(OGSGG_MODULE_DIR "/libogsgg_cmd_ontology.so");
  EXPECT_THAT(ontology, HasSubstr("libraptor2"));
  for (const char* heavy : {"libtorch", "libopencv", "libhdf5", "libgvc"})
    EXPECT_EQ(ontology.find(heavy), std::string::npos) << heavy << " in\n" << ontology;
  for (const char* module : {"evaluate", "predict", "dataset", "vectors", "synth"}) {
    const std::string deps = ldd(OGSGG_MODULE_DIR "/libogsgg_cmd_" + std::string(module) + ".so");
    ASSERT_THAT(deps, HasSubstr("libc.so")) << module;
    EXPECT_EQ(deps.find("libtorch"), std::string::npos) << module << "\n" << deps;
    // imgcodecs (GDAL and ~140 libraries) is loaded only when an image is read or written.
    EXPECT_EQ(deps.find("libopencv_imgcodecs"), std::string::npos) << module << "\n" << deps;
    EXPECT_EQ(deps.find("libopencv_highgui"), std::string::npos) << module << "\n" << deps;
  }
#ifdef OGSGG_STUDIO
  const std::string studio = ldd(OGSGG_STUDIO);
  ASSERT_THAT(studio, HasSubstr("libQt6Widgets"));
  EXPECT_EQ(studio.find("libtorch"), std::string::npos) << studio;
  EXPECT_EQ(studio.find("libc10"), std::string::npos) << studio;
#endif
}

}  // namespace
}  // namespace ogsgg

namespace ogsgg {
namespace {

// Issue 29: class restrictions and chains from the command line, on a small kitchen that has them.
class RestrictionsCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir = test::scratchDir("cli-restrictions");
    Dataset ds;
    for (const char* c : {"person", "chair", "cup", "table", "room", "drawer", "knob"}) ds.classes.add(c);
    for (const char* p : {"sitting on", "on", "in", "has part"}) ds.predicates.add(p);
    // person 1 on chairs 1 and 2 (≤ 1 sitting on), cup on table in room (on ∘ in ⊑ in), drawer has part knob (∀ has part.handle).
    ds.images.push_back({"k1", 100, 100,
                         {{0, {0, 0, 10, 10}}, {1, {10, 0, 10, 10}}, {1, {20, 0, 10, 10}}, {2, {30, 0, 5, 5}}, {3, {30, 5, 20, 10}},
                          {4, {0, 0, 100, 100}}, {5, {60, 60, 20, 20}}, {6, {65, 65, 3, 3}}},
                         {{0, 0, 1}, {0, 0, 2}, {3, 1, 4}, {4, 2, 5}, {6, 3, 7}}, {}});
    ASSERT_TRUE(writeOgsggJson(ds, dir + "/k.json", dir + "/k-names.json"));
  }
  std::string dir;
  const std::string kitchen = test::repoPath("tests/data/ontology/kitchen-restrictions.ttl");
};

TEST_F(RestrictionsCli, InfoSaysWhatEachRestrictionDoesAndListsTheChains) {
  const CliRun r = ogsgg("ontology info " + kitchen);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("\u2200 has part.handle  \u2014 prunes  [kitchen-restrictions.ttl:"));
  EXPECT_THAT(r.out, HasSubstr("\u2203 has part.handle  \u2014 expected"));
  EXPECT_THAT(r.out, HasSubstr("\u2264 1 sitting on  \u2014 at most one"));
  EXPECT_THAT(r.out, HasSubstr("Property chains (1, in the closure with --semantics restrictions):\n  on \u2218 in \u2291 in\n"));
  EXPECT_THAT(r.out, HasSubstr("Unsupported constructs (0"));
}

TEST_F(RestrictionsCli, ConstraintsUnderBothSemantics) {
  CliRun r = ogsgg("ontology constraints " + kitchen + " -o " + dir + "/c.json");
  ASSERT_EQ(r.code, 0) << r.out;
  // 7 classes, 5 predicates; sitting on needs a person subject: 7·7·5 − 6·7 = 203 cells (the paper's); ∀ has part.handle
  // on drawer clears drawer has part x and x part of drawer for the 6 classes that are not handles: 191.
  EXPECT_THAT(r.out, HasSubstr("191 allowed cells"));
  r = ogsgg("ontology constraints " + kitchen + " -o " + dir + "/c.json --semantics paper");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("203 allowed cells"));
  r = ogsgg("ontology constraints " + kitchen + " --semantics owl");
  EXPECT_NE(r.code, 0);
  EXPECT_THAT(r.out, HasSubstr("--semantics"));
}

TEST_F(RestrictionsCli, CheckAndClosureWithTheRuleOfEachImpliedTriplet) {
  CliRun r = ogsgg("ontology check " + kitchen + " " + dir + "/k.json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("image k1: at most one: person 1 has 2 (chair 1, chair 2) where person says \u2264 1 sitting on"));
  EXPECT_THAT(r.out, HasSubstr("image k1: class restriction: drawer 1 has part knob 1: drawer says \u2200 has part.handle; knob 1 is a knob"));
  r = ogsgg("ontology check " + kitchen + " " + dir + "/k.json --semantics paper");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("at most one")));
  r = ogsgg("ontology closure " + kitchen + " " + dir + "/k.json -o " + dir + "/closed.json --explain");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("image k1: cup 1 in room 1: chain on \u2218 in \u2291 in, from cup 1 on table 1"));
  EXPECT_THAT(r.out, HasSubstr(": chain 1"));
  r = ogsgg("ontology closure " + kitchen + " " + dir + "/k.json -o " + dir + "/closed.json --semantics paper --explain");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("chain")));
}

}  // namespace
}  // namespace ogsgg
