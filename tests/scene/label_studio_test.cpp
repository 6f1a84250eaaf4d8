// Label Studio's JSON export: two annotators of the same images kept apart, relation directions, boxes from
// percent, an upload's file name, what is refused, the export written with its labelling config, and round trips.

#include "core/scene/formats/label_studio.h"

#include <cmath>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/generated_dataset.h"
#include "tests/support/field_case.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

// Two tasks, two annotators (user 1 and user 7, the second given as a user object), one cancelled annotation.
const char* kExport = R"([
 {"id": 1, "data": {"image": "/data/upload/3/2b3c4d5e-0007.jpg"},
  "annotations": [
   {"id": 11, "completed_by": 1, "was_cancelled": false, "result": [
     {"id": "a1", "type": "rectanglelabels", "from_name": "label", "to_name": "image", "original_width": 640, "original_height": 480,
      "image_rotation": 0, "value": {"x": 1.5625, "y": 4.1666666666666667, "width": 15.625, "height": 62.5, "rotation": 0, "rectanglelabels": ["person"]}},
     {"id": "a2", "type": "rectanglelabels", "from_name": "label", "to_name": "image", "original_width": 640, "original_height": 480,
      "image_rotation": 0, "value": {"x": 50, "y": 50, "width": 25, "height": 25, "rotation": 0, "rectanglelabels": ["chair"]}},
     {"from_id": "a1", "to_id": "a2", "type": "relation", "direction": "right", "labels": ["sitting on"]}]},
   {"id": 12, "completed_by": {"id": 7, "email": "lead@example.org"}, "result": [
     {"id": "b1", "type": "rectanglelabels", "original_width": 640, "original_height": 480,
      "value": {"x": 2, "y": 4, "width": 15, "height": 62, "rotation": 0, "rectanglelabels": ["person"]}},
     {"id": "b2", "type": "rectanglelabels", "original_width": 640, "original_height": 480,
      "value": {"x": 50, "y": 50, "width": 25, "height": 25, "rotation": 0, "rectanglelabels": ["chair"]}},
     {"from_id": "b2", "to_id": "b1", "type": "relation", "direction": "left", "labels": ["sitting on"]},
     {"from_id": "b1", "to_id": "b2", "type": "relation", "direction": "bi", "labels": ["next to"]}]},
   {"id": 13, "completed_by": 9, "was_cancelled": true, "result": []}]},
 {"id": 2, "data": {"image": "/data/local-files/?d=robot/0009.png"},
  "annotations": [{"id": 21, "completed_by": 1, "result": []}]}
])";

std::string save(const std::string& text) {
  const std::string path = test::scratchDir("label-studio") + "/export.json";
  std::ofstream(path) << text;
  return path;
}

TEST(LabelStudio, TwoAnnotatorsAreKeptApart) {
  const std::string path = save(kExport);
  ASSERT_EQ(datasetFormatFor(path)->name(), "label-studio");
  auto all = readLabelStudioAnnotators(path);
  ASSERT_TRUE(all) << all.error().what();
  ASSERT_EQ(all->size(), 2u);  // user 9 cancelled theirs
  const AnnotatorDataset &one = (*all)[0], &lead = (*all)[1];
  EXPECT_EQ(one.annotator, "1");
  EXPECT_EQ(lead.annotator, "lead@example.org");
  EXPECT_EQ(one.dataset.classes, Vocabulary({"person", "chair"}));
  EXPECT_EQ(one.dataset.predicates, Vocabulary({"sitting on", "next to"}));  // shared vocabularies
  ASSERT_EQ(one.dataset.images.size(), 2u);
  EXPECT_EQ(one.dataset.images[0].id, "0007");  // the upload's 8-hex prefix dropped
  EXPECT_EQ(one.dataset.images[1].id, "0009");
  const SceneGraph& g = one.dataset.images[0];
  EXPECT_EQ(g.width, 640);
  EXPECT_EQ(g.height, 480);
  EXPECT_NEAR(g.objects[0].box.x, 10, 1e-9);
  EXPECT_NEAR(g.objects[0].box.y, 20, 1e-9);
  EXPECT_NEAR(g.objects[0].box.w, 100, 1e-9);
  EXPECT_NEAR(g.objects[0].box.h, 300, 1e-9);
  EXPECT_EQ(g.triplets, (std::vector<Triplet>{{0, 0, 1}}));
  ASSERT_EQ(lead.dataset.images.size(), 1u);
  // "left": from b2 to b1 reads b1 sitting on b2; "bi": both ways.
  EXPECT_EQ(lead.dataset.images[0].triplets, (std::vector<Triplet>{{0, 0, 1}, {0, 1, 1}, {1, 1, 0}}));

  auto which = readDataset(path);
  ASSERT_FALSE(which);
  EXPECT_THAT(which.error().what(), HasSubstr("2 annotators (1, lead@example.org): say whose with --annotator"));
  DatasetReadOptions lead7;
  lead7.annotator = "lead@example.org";
  auto ds = readDataset(path, lead7);
  ASSERT_TRUE(ds) << ds.error().what();
  EXPECT_EQ(ds->images.size(), 1u);
}

TEST(LabelStudio, WritesTheExportAndItsLabellingConfig) {
  auto sample = readDataset(test::repoPath("sample_data/teresa-like/teresa-like.json"));
  ASSERT_TRUE(sample);
  const std::string path = test::scratchDir("label-studio-write") + "/tasks.json";
  ASSERT_TRUE(writeDataset(*sample, path, "label-studio"));
  std::ifstream config(labelStudioConfigPath(path));
  const std::string xml((std::istreambuf_iterator<char>(config)), std::istreambuf_iterator<char>());
  EXPECT_THAT(xml, HasSubstr("<RectangleLabels name=\"label\" toName=\"image\">"));
  EXPECT_THAT(xml, HasSubstr("<Label value=\"walking frame\"/>"));
  EXPECT_THAT(xml, HasSubstr("<Relation value=\"sitting on\"/>"));
  for (const Dataset& ds : {*sample, test::generatedDataset(1000, false, false)}) {
    ASSERT_TRUE(writeDataset(ds, path, "label-studio"));
    ASSERT_EQ(datasetFormatFor(path)->name(), "label-studio");
    auto back = readDataset(path);
    ASSERT_TRUE(back) << back.error().what();
    // Classes and predicates as first used, so compare by name; boxes exactly.
    ASSERT_EQ(back->images.size(), ds.images.size());
    for (size_t i = 0; i < ds.images.size(); ++i) {
      const SceneGraph &a = ds.images[i], &b = back->images[i];
      EXPECT_EQ(b.id, a.id);
      ASSERT_EQ(b.objects.size(), a.objects.size());
      if (!a.objects.empty()) {
        EXPECT_EQ(b.width, a.width);
        EXPECT_EQ(b.height, a.height);
      }
      for (size_t k = 0; k < a.objects.size(); ++k) {
        EXPECT_EQ(back->classes.name(b.objects[k].cls), ds.classes.name(a.objects[k].cls));
        EXPECT_EQ(b.objects[k].box, a.objects[k].box) << "image " << a.id << " object " << k;  // (quarter pixels too)
      }
      ASSERT_EQ(b.triplets.size(), a.triplets.size());
      for (size_t k = 0; k < a.triplets.size(); ++k) {
        EXPECT_EQ(b.triplets[k].s, a.triplets[k].s);
        EXPECT_EQ(b.triplets[k].o, a.triplets[k].o);
        EXPECT_EQ(back->predicates.name(b.triplets[k].p), ds.predicates.name(a.triplets[k].p));
      }
    }
  }
}

using BadCase = test::FieldCase;

class LabelStudioBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(LabelStudioBad, RefusedWithTheFieldAndTheReason) {
  const BadCase& c = GetParam();
  const std::string text = test::withCase(kExport, c);
  ASSERT_FALSE(text.empty()) << c.from;
  auto ds = parseLabelStudio(text, "export.json");
  ASSERT_FALSE(ds);
  EXPECT_EQ(ds.error().field, c.field) << ds.error().what();
  EXPECT_THAT(ds.error().what(), HasSubstr(c.message));
}

INSTANTIATE_TEST_SUITE_P(
    Fields, LabelStudioBad,
    ::testing::Values(BadCase{"Rotated", "\"width\": 25, \"height\": 25, \"rotation\": 0, \"rectanglelabels\": [\"chair\"]}},\n     {\"from_id\": \"a1\"",
                              "\"width\": 25, \"height\": 25, \"rotation\": 30, \"rectanglelabels\": [\"chair\"]}},\n     {\"from_id\": \"a1\"",
                              "[0].annotations[0].result[1].value.rotation", "rotated"},
                      BadCase{"Polygon", "\"id\": \"a2\", \"type\": \"rectanglelabels\"", "\"id\": \"a2\", \"type\": \"polygonlabels\"",
                              "[0].annotations[0].result[1].type", "\"polygonlabels\" regions are not read"},
                      BadCase{"UnlabelledRelation", "\"direction\": \"right\", \"labels\": [\"sitting on\"]", "\"direction\": \"right\", \"labels\": []",
                              "[0].annotations[0].result[2].labels", "exactly one label"},
                      BadCase{"UnknownRegion", "{\"from_id\": \"a1\", \"to_id\": \"a2\"", "{\"from_id\": \"a1\", \"to_id\": \"zz\"",
                              "[0].annotations[0].result[2].to_id", "names no rectangle"},
                      BadCase{"Direction", "\"direction\": \"right\"", "\"direction\": \"up\"", "[0].annotations[0].result[2].direction", "right, left or bi"},
                      BadCase{"TwoLabels", "\"rectanglelabels\": [\"person\"]}},\n     {\"id\": \"a2\"", "\"rectanglelabels\": [\"person\", \"chair\"]}},\n     {\"id\": \"a2\"",
                              "[0].annotations[0].result[0].value.rectanglelabels", "exactly one label"},
                      BadCase{"NoImage", "\"data\": {\"image\": \"/data/local-files", "\"data\": {\"img\": \"/data/local-files", "[1].data.image", "missing"},
                      BadCase{"OtherSize", "\"original_width\": 640, \"original_height\": 480,\n      \"image_rotation\": 0, \"value\": {\"x\": 50",
                              "\"original_width\": 800, \"original_height\": 480,\n      \"image_rotation\": 0, \"value\": {\"x\": 50", "[0].annotations[0].result[1]",
                              "another image size"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace ogsgg
