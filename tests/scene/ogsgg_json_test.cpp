#include "core/scene/formats/ogsgg_json.h"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

const std::string kNames = R"({"objs": ["person", "chair", "cup"], "attrs": [], "rels": ["sitting on", "holding"]})";
const std::string kImages =
    R"([{"id": 7, "w": 640, "h": 480, "objs": [{"v": 0, "bb": [10, 20, 100, 200]}, {"v": 1, "bb": [50, 150, 80, 90]}, {"v": 2, "bb": [5, 5, 10, 10]}],
         "rels": [{"si": 0, "sv": 0, "di": 1, "dv": 1, "v": [0]}, {"si": 0, "sv": 0, "di": 2, "dv": 2, "v": [1]}]}])";

TEST(OgsggJson, ReadsImagesObjectsAndTriplets) {
  auto ds = parseOgsggJson(kImages, kNames, "d.json", "n.json");
  ASSERT_TRUE(ds) << ds.error().what();
  ASSERT_EQ(ds->images.size(), 1u);
  const SceneGraph& g = ds->images[0];
  EXPECT_EQ(g.id, "7");
  EXPECT_EQ(g.width, 640);
  ASSERT_EQ(g.objects.size(), 3u);
  EXPECT_EQ(g.objects[1].box, (Box{50, 150, 80, 90}));
  EXPECT_EQ(g.triplets, (std::vector<Triplet>{{0, 0, 1}, {0, 1, 2}}));
  EXPECT_EQ(ds->predicates.name(1), "holding");
}

TEST(OgsggJson, RoundTripPlainAndXz) {
  auto ds = parseOgsggJson(kImages, kNames, "d.json", "n.json");
  ASSERT_TRUE(ds);
  const std::string dir = test::scratchDir("ogsgg-json");
  for (const std::string name : {"out.json", "out.json.xz"}) {
    ASSERT_TRUE(writeOgsggJson(*ds, dir + "/" + name, dir + "/out-names.json"));
    auto back = readOgsggJson(dir + "/" + name, dir + "/out-names.json");
    ASSERT_TRUE(back) << back.error().what();
    EXPECT_EQ(back->classes, ds->classes);
    EXPECT_EQ(back->predicates, ds->predicates);
    ASSERT_EQ(back->images.size(), 1u);
    EXPECT_EQ(back->images[0].objects, ds->images[0].objects);
    EXPECT_EQ(back->images[0].triplets, ds->images[0].triplets);
  }
  EXPECT_EQ(defaultNamesPath(dir + "/out.json.xz"), dir + "/out-names.json");
}

// A detector's proposals carry their confidence; annotated boxes have none, and none is written for them.
TEST(OgsggJson, ProposalScoresRoundTrip) {
  auto ds = parseOgsggJson(
      R"([{"id": "a", "w": 64, "h": 48, "objs": [{"v": 0, "bb": [1, 2, 3, 4], "score": 0.8125}, {"v": 1, "bb": [5, 6, 7, 8]}, {"v": 2, "bb": [1, 1, 2, 2], "score": 0.1}]}])",
      kNames, "d.json", "n.json");
  ASSERT_TRUE(ds) << ds.error().what();
  const auto& objects = ds->images[0].objects;
  EXPECT_EQ(objects[0].score, 0.8125f);
  EXPECT_FALSE(objects[1].score.has_value());
  const std::string dir = test::scratchDir("ogsgg-json-scores");
  ASSERT_TRUE(writeOgsggJson(*ds, dir + "/d.json", dir + "/d-names.json"));
  std::ifstream in(dir + "/d.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_THAT(text, HasSubstr("\"score\":0.1}"));
  size_t scores = 0;
  for (size_t at = text.find("\"score\""); at != std::string::npos; at = text.find("\"score\"", at + 1)) ++scores;
  EXPECT_EQ(scores, 2u) << text;
  auto back = readOgsggJson(dir + "/d.json", dir + "/d-names.json");
  ASSERT_TRUE(back) << back.error().what();
  EXPECT_EQ(back->images[0].objects, objects);
  for (const char* bad : {"1.5", "-0.1", "\"high\"", "null"}) {
    const std::string images = std::string(R"([{"id": 1, "w": 64, "h": 48, "objs": [{"v": 0, "bb": [1, 2, 3, 4], "score": )") + bad + "}]}]";
    auto r = parseOgsggJson(images, kNames, "d.json", "n.json");
    ASSERT_FALSE(r) << bad;
    EXPECT_THAT(r.error().what(), HasSubstr("([0].objs[0].score): must be a number from 0 to 1"));
  }
}

struct BadCase {
  const char* name;
  const char* images;
  const char* expected;
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

class OgsggJsonBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(OgsggJsonBad, RejectedWithFieldAndReason) {
  auto ds = parseOgsggJson(GetParam().images, kNames, "d.json", "n.json");
  ASSERT_FALSE(ds);
  EXPECT_THAT(ds.error().what(), HasSubstr(GetParam().expected));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, OgsggJsonBad,
    ::testing::Values(
        BadCase{"NotAList", "{}", "d.json: must hold a JSON list of images"},
        BadCase{"ClassOutOfRange", "[{\"id\": 1, \"w\": 640, \"h\": 480, \"objs\": [{\"v\": 9, \"bb\": [0,0,1,1]}]}]",
                "d.json ([0].objs[0].v): class id 9 is outside the 3 classes of n.json"},
        BadCase{"NegativeBox", "[{\"id\": 1, \"w\": 640, \"h\": 480, \"objs\": [{\"v\": 0, \"bb\": [0,0,-1,1]}]}]",
                "([0].objs[0].bb): box width and height must be positive"},
        BadCase{"ObjectIndexOutOfRange", "[{\"id\": 1, \"w\": 640, \"h\": 480, \"objs\": [{\"v\": 0, \"bb\": [0,0,1,1]}], \"rels\": [{\"si\": 0, \"di\": 3, \"v\": [0]}]}]",
                "([0].rels[0]): object index out of range (the image has 1 objects)"},
        BadCase{"PredicateOutOfRange", "[{\"id\": 1, \"w\": 640, \"h\": 480, \"objs\": [{\"v\": 0, \"bb\": [0,0,1,1]}, {\"v\": 1, \"bb\": [0,0,1,1]}], "
                "\"rels\": [{\"si\": 0, \"di\": 1, \"v\": [5]}]}]",
                "([0].rels[0].v): predicate id outside the 2 predicates of n.json"},
        BadCase{"ClassMismatch", "[{\"id\": 1, \"w\": 640, \"h\": 480, \"objs\": [{\"v\": 0, \"bb\": [0,0,1,1]}, {\"v\": 1, \"bb\": [0,0,1,1]}], "
                "\"rels\": [{\"si\": 0, \"sv\": 2, \"di\": 1, \"v\": [0]}]}]",
                "([0].rels[0].sv): does not match the class of object 0"},
        BadCase{"MissingHeight", "[{\"id\": 1, \"w\": 640, \"objs\": []}]", "([0].h): missing or not an integer"},
        BadCase{"TruncatedJson", "[1, 2", "d.json:1: is not valid JSON: it ends before the document does (truncated?)"}),
    [](const ::testing::TestParamInfo<BadCase>& info) { return std::string(info.param.name); });

TEST(OgsggJson, MissingFilesAreNamed) {
  auto ds = readOgsggJson("/nonexistent/scene.json", "/nonexistent/names.json");
  ASSERT_FALSE(ds);
  EXPECT_EQ(ds.error().what(), "/nonexistent/names.json: no such file");
}

}  // namespace
}  // namespace ogsgg
