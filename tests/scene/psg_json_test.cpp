// OpenPSG's psg.json: a file shaped as OpenPSG ships it (thing and stuff classes, masks' fields, string image ids,
// test_image_ids), the split, round trips of the sample and of a generated 1,000-image set (everything but detector
// scores, which PSG has no field for), and each inconsistency refused with its field.

#include "core/scene/formats/psg_json.h"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/generated_dataset.h"
#include "tests/support/field_case.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

const char* kPsg = R"({
  "thing_classes": ["person", "chair", "cup"],
  "stuff_classes": ["floor", "wall"],
  "predicate_classes": ["over", "in front of", "sitting on"],
  "test_image_ids": ["107900"],
  "data": [
    {"file_name": "train2017/000000000009.jpg", "height": 480, "width": 640, "image_id": "9",
     "pan_seg_file_name": "panoptic_train2017/000000000009.png",
     "segments_info": [{"id": 3226956, "category_id": 0, "iscrowd": 0, "isthing": 1, "area": 1000}],
     "annotations": [{"bbox": [10, 20, 110, 320], "bbox_mode": 0, "category_id": 0},
                     {"bbox": [50.5, 200.25, 170.5, 350.25], "bbox_mode": 0, "category_id": 1},
                     {"bbox": [0, 400, 640, 480], "bbox_mode": 0, "category_id": 3}],
     "relations": [[0, 1, 2], [1, 2, 0]]},
    {"file_name": "val2017/000000107900.jpg", "height": 600, "width": 800, "image_id": "107900",
     "annotations": [{"bbox": [1, 2, 4, 6], "bbox_mode": 0, "category_id": 4}], "relations": []}
  ]
})";

TEST(PsgJson, ReadsOpenPsgsLayoutAndSplit) {
  const std::string path = test::scratchDir("psg") + "/psg.json";
  std::ofstream(path) << kPsg;
  ASSERT_EQ(datasetFormatFor(path)->name(), "psg");
  DatasetReadOptions all;
  all.split = DatasetSplit::All;
  auto ds = readDataset(path, all);
  ASSERT_TRUE(ds) << ds.error().what();
  EXPECT_EQ(ds->classes, Vocabulary({"person", "chair", "cup", "floor", "wall"}));  // things, then stuff
  EXPECT_EQ(ds->predicates, Vocabulary({"over", "in front of", "sitting on"}));
  ASSERT_EQ(ds->images.size(), 2u);
  const SceneGraph& a = ds->images[0];
  EXPECT_EQ(a.id, "000000000009");
  EXPECT_EQ(a.objects[1].box, (Box{50.5, 200.25, 120, 150}));
  EXPECT_EQ(a.objects[2].cls, 3);  // floor: a stuff class
  EXPECT_EQ(a.triplets, (std::vector<Triplet>{{0, 2, 1}, {1, 0, 2}}));  // [s, o, p]
  auto train = readDataset(path);  // the default split: Train, the images not in test_image_ids
  ASSERT_TRUE(train);
  ASSERT_EQ(train->images.size(), 1u);
  EXPECT_EQ(train->images[0].id, "000000000009");
  DatasetReadOptions test;
  test.split = DatasetSplit::Test;
  auto t = readDataset(path, test);
  ASSERT_TRUE(t);
  ASSERT_EQ(t->images.size(), 1u);
  EXPECT_EQ(t->images[0].id, "000000107900");
}

TEST(PsgJson, RoundTripsEverythingButScores) {
  auto sample = readDataset(test::repoPath("sample_data/teresa-like/teresa-like.json"));
  ASSERT_TRUE(sample) << sample.error().what();
  for (const Dataset& ds : {*sample, test::generatedDataset(1000, true, false), test::generatedDataset(1000, false, false)}) {
    const std::string path = test::scratchDir("psg-roundtrip") + "/psg.json";
    ASSERT_TRUE(writeDataset(ds, path, "psg"));
    ASSERT_EQ(datasetFormatFor(path)->name(), "psg");
    auto back = readDataset(path);
    ASSERT_TRUE(back) << back.error().what();
    EXPECT_EQ(back->classes, ds.classes);
    EXPECT_EQ(back->predicates, ds.predicates);
    EXPECT_EQ(back->images, ds.images);
  }
  // A detector score is what PSG cannot hold.
  const Dataset scored = test::generatedDataset(50, true, true);
  const std::string path = test::scratchDir("psg-scores") + "/psg.json";
  ASSERT_TRUE(writeDataset(scored, path, "psg"));
  auto back = readDataset(path);
  ASSERT_TRUE(back);
  for (const SceneGraph& g : back->images)
    for (const SceneObject& o : g.objects) EXPECT_FALSE(o.score);
}

using BadCase = test::FieldCase;

class PsgBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(PsgBad, RefusedWithTheFieldAndTheReason) {
  const BadCase& c = GetParam();
  const std::string text = test::withCase(kPsg, c);
  ASSERT_FALSE(text.empty()) << c.from;
  auto ds = parsePsgJson(text, "psg.json");
  ASSERT_FALSE(ds);
  EXPECT_EQ(ds.error().field, c.field) << ds.error().what();
  EXPECT_THAT(ds.error().what(), HasSubstr(c.message));
}

INSTANTIATE_TEST_SUITE_P(
    Fields, PsgBad,
    ::testing::Values(BadCase{"Category", "\"category_id\": 4", "\"category_id\": 5", "data[1].annotations[0].category_id", "5 thing and stuff classes"},
                      BadCase{"Relation", "[1, 2, 0]", "[1, 3, 0]", "data[0].relations[1]", "outside the image's 3 annotations"},
                      BadCase{"Predicate", "[1, 2, 0]", "[1, 2, 3]", "data[0].relations[1]", "3 predicate_classes"},
                      BadCase{"ShortRelation", "[1, 2, 0]", "[1, 2]", "data[0].relations[1]", "[subject, object, predicate]"},
                      BadCase{"InvertedBox", "[1, 2, 4, 6]", "[4, 2, 1, 6]", "data[1].annotations[0].bbox", "width"},
                      BadCase{"Mode", "\"bbox_mode\": 0, \"category_id\": 4", "\"bbox_mode\": 2, \"category_id\": 4", "data[1].annotations[0].bbox_mode",
                              "neither 0"},
                      BadCase{"RepeatedClass", "\"wall\"", "\"floor\"", "stuff_classes[1]", "repeats the name"},
                      BadCase{"NoData", "\"data\"", "\"images\"", "data", "missing"},
                      BadCase{"NoImageId", "\"image_id\": \"9\"", "\"imageid\": \"9\"", "data[0].image_id", "missing"}),
    [](const auto& info) { return std::string(info.param.name); });

}  // namespace
}  // namespace ogsgg
