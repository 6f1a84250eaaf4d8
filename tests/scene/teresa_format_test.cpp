// TERESA folders: reading the layout, and each kind of bad input by its message.

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/scene/formats/gqa_tags.h"
#include "core/scene/formats/teresa_format.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

struct Folder {
  std::string dir;
  explicit Folder(const std::string& name) : dir(test::scratchDir(name)) {}
  Folder& file(const std::string& name, const std::string& text) {
    std::ofstream(dir + "/" + name) << text;
    return *this;
  }
  Result<Dataset> read() const { return TeresaFormat().read(dir, {}); }
};

TEST(TeresaFormat, ReadsBoxesAndRelations) {
  Folder f("teresa-read");
  f.file("labels.txt", "person\nchair\nWalkingFrame\n")
      .file("3.txt", "0 0.5 0.5 0.25 0.5\n1 0.25 0.75 0.125 0.25\n1 0.75 0.75 0.125 0.25\n2 0.1 0.9 0.1 0.1\n")
      .file("10.txt", "1 0.5 0.5 0.5 0.5\n")
      .file("relations.txt", "3\nperson#1 sitting on chair#2\nWalkingFrame#1 next to chair#1\n\n10\n");
  auto ds = f.read();
  ASSERT_TRUE(ds) << ds.error().what();
  ASSERT_EQ(ds->images.size(), 2u);
  EXPECT_EQ(ds->images[0].id, "3");  // numeric order: 3 before 10
  EXPECT_EQ(ds->images[0].objects[0].box, (Box{240, 120, 160, 240}));
  EXPECT_EQ(ds->predicates.names(), (std::vector<std::string>{"sitting on", "next to"}));
  EXPECT_EQ(ds->images[0].triplets, (std::vector<Triplet>{{0, 0, 2}, {3, 1, 1}}));
  EXPECT_TRUE(ds->images[1].triplets.empty());
}

// Ids that are not all numbers still come in natural order (the folder stores no order).
TEST(TeresaFormat, NaturalOrderOfIds) {
  Folder f("teresa-natural");
  f.file("labels.txt", "chair\n");
  for (const char* id : {"room10", "room9", "room100", "room1"}) f.file(std::string(id) + ".txt", "0 0.5 0.5 0.5 0.5\n");
  auto ds = f.read();
  ASSERT_TRUE(ds) << ds.error().what();
  std::vector<std::string> ids;
  for (const SceneGraph& g : ds->images) ids.push_back(g.id);
  EXPECT_EQ(ids, (std::vector<std::string>{"room1", "room9", "room10", "room100"}));
}

struct BadTeresa {
  const char* name;
  const char* labels;
  const char* boxes;
  const char* relations;
  const char* expected;
};
void PrintTo(const BadTeresa& c, std::ostream* os) { *os << c.name; }

class TeresaBad : public ::testing::TestWithParam<BadTeresa> {};

TEST_P(TeresaBad, ClearError) {
  const BadTeresa& c = GetParam();
  Folder f(std::string("teresa-bad-") + c.name);
  f.file("labels.txt", c.labels).file("1.txt", c.boxes);
  if (*c.relations) f.file("relations.txt", c.relations);
  auto ds = f.read();
  ASSERT_FALSE(ds);
  EXPECT_THAT(ds.error().what(), HasSubstr(c.expected));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, TeresaBad,
    ::testing::Values(BadTeresa{"ClassOutOfRange", "person\n", "3 0.5 0.5 0.1 0.1\n", "", "1.txt:1: class id 3 is outside the 1 classes"},
                      BadTeresa{"NotYolo", "person\n", "0 0.5 0.5 0.1\n", "", "1.txt:1: expected a YOLO line"},
                      BadTeresa{"EmptyBox", "person\n", "0 0.5 0.5 0 0.1\n", "", "1.txt:1: box width and height must be positive"},
                      BadTeresa{"UnknownImage", "person\n", "0 0.5 0.5 0.1 0.1\n", "7\n", "relations.txt:1: image 7 has no 7.txt"},
                      BadTeresa{"ObjectOutOfRange", "person\nchair\n", "0 0.5 0.5 0.1 0.1\n1 0.5 0.5 0.1 0.1\n", "1\nperson#1 on chair#2\n",
                                "relations.txt:2: image 1 has 1 object(s) of class chair, not 2"},
                      BadTeresa{"UnknownClass", "person\n", "0 0.5 0.5 0.1 0.1\n", "1\nperson#1 on sofa#1\n",
                                "relations.txt:2: class \"sofa\" is not in labels.txt"},
                      BadTeresa{"RelationBeforeImage", "person\n", "0 0.5 0.5 0.1 0.1\n", "person#1 near person#1\n",
                                "relations.txt:1: a relation before any image id line"},
                      BadTeresa{"DuplicateLabel", "person\nPerson\n", "0 0.5 0.5 0.1 0.1\n", "", "labels.txt:2:"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(GqaTags, ReadAndApplied) {
  const std::string dir = test::scratchDir("gqa");
  std::ofstream(dir + "/sceneGraphs.json") << R"({"1": {"width": 640, "height": 480, "location": "indoors", "weather": "none", "objects": {}},
                                                 "2": {"location": "outdoors", "objects": {}}})";
  auto tags = readGqaTags(dir + "/sceneGraphs.json");
  ASSERT_TRUE(tags) << tags.error().what();
  EXPECT_EQ(tags->at("1").at("location"), "indoors");
  EXPECT_EQ(tags->at("1").count("width"), 0u);
  Dataset ds;
  ds.images.resize(3);
  ds.images[0].id = "2";
  ds.images[1].id = "1";
  ds.images[2].id = "99";
  EXPECT_EQ(applyTags(ds, *tags), 2u);
  EXPECT_EQ(ds.images[1].tags.at("location"), "indoors");
  std::ofstream(dir + "/bad.json") << "[1, 2]";
  auto bad = readGqaTags(dir + "/bad.json");
  ASSERT_FALSE(bad);
  EXPECT_THAT(bad.error().message, HasSubstr("not a GQA scene-graph file"));
}

}  // namespace
}  // namespace ogsgg
