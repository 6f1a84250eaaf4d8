// SGG-Benchmark's COCO with relations: a file as SGG-Annotate writes it (category ids from 1, not contiguous, image
// files in a folder), the round trip of the sample set and of a generated 1,000-image set, detection by content,
// and each inconsistency refused with its field.

#include "core/scene/formats/coco_relations.h"

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/scene/formats/ogsgg_json.h"
#include "tests/support/generated_dataset.h"
#include "tests/support/field_case.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

const char* kAnnotated = R"({
  "info": {"description": "kitchen, split test"},
  "images": [{"id": 7, "file_name": "images/0007.jpg", "width": 640, "height": 480},
             {"id": 9, "file_name": "images/0009.png", "width": 800, "height": 600}],
  "annotations": [{"id": 100, "image_id": 7, "category_id": 3, "bbox": [10, 20, 100, 300], "area": 30000, "iscrowd": 0},
                  {"id": 101, "image_id": 7, "category_id": 5, "bbox": [50.5, 200.25, 120, 150], "area": 18075, "iscrowd": 0},
                  {"id": 102, "image_id": 9, "category_id": 3, "bbox": [1, 2, 3, 4], "area": 12, "iscrowd": 0}],
  "categories": [{"id": 3, "name": "person", "supercategory": "none"}, {"id": 5, "name": "chair", "supercategory": "none"}],
  "rel_categories": [{"id": 1, "name": "sitting on"}, {"id": 2, "name": "next to"}],
  "rel_annotations": [{"id": 0, "subject_id": 100, "predicate_id": 1, "object_id": 101, "image_id": 7},
                      {"id": 1, "subject_id": 101, "predicate_id": 2, "object_id": 100, "image_id": 7}]
})";

std::string write(const std::string& name, const std::string& text) {
  const std::string path = test::scratchDir("coco") + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(CocoRelations, ReadsWhatSggAnnotateWrites) {
  const std::string path = write("kitchen.json", kAnnotated);
  ASSERT_EQ(datasetFormatFor(path)->name(), "sgg-coco");
  auto ds = readDataset(path);
  ASSERT_TRUE(ds) << ds.error().what();
  EXPECT_EQ(ds->classes, Vocabulary({"person", "chair"}));
  EXPECT_EQ(ds->predicates, Vocabulary({"sitting on", "next to"}));
  ASSERT_EQ(ds->images.size(), 2u);
  const SceneGraph& a = ds->images[0];
  EXPECT_EQ(a.id, "0007");  // the file's name: the studio finds images/0007.jpg by it
  EXPECT_EQ(a.width, 640);
  EXPECT_EQ(a.height, 480);
  ASSERT_EQ(a.objects.size(), 2u);
  EXPECT_EQ(a.objects[1].cls, 1);
  EXPECT_EQ(a.objects[1].box, (Box{50.5, 200.25, 120, 150}));
  EXPECT_EQ(a.triplets, (std::vector<Triplet>{{0, 0, 1}, {1, 1, 0}}));
  EXPECT_EQ(ds->images[1].objects.size(), 1u);
  EXPECT_TRUE(ds->images[1].triplets.empty());
}

TEST(CocoRelations, RoundTripsTheSampleAndAGeneratedSetExactly) {
  auto sample = readDataset(test::repoPath("sample_data/teresa-like/teresa-like.json"));
  ASSERT_TRUE(sample) << sample.error().what();
  for (const Dataset& ds : {*sample, test::generatedDataset(1000, true), test::generatedDataset(1000, false)}) {
    const std::string path = test::scratchDir("coco-roundtrip") + "/set.json";
    ASSERT_TRUE(writeDataset(ds, path, "sgg-coco"));
    ASSERT_EQ(datasetFormatFor(path)->name(), "sgg-coco");
    auto back = readDataset(path);
    ASSERT_TRUE(back) << back.error().what();
    EXPECT_EQ(back->classes, ds.classes);
    EXPECT_EQ(back->predicates, ds.predicates);
    EXPECT_EQ(back->images, ds.images);  // ids, sizes, boxes bit for bit, scores, triplets in order, tags
  }
}

using BadCase = test::FieldCase;

class CocoBad : public ::testing::TestWithParam<BadCase> {};

TEST_P(CocoBad, RefusedWithTheFieldAndTheReason) {
  const BadCase& c = GetParam();
  const std::string text = test::withCase(kAnnotated, c);
  ASSERT_FALSE(text.empty()) << c.from;
  auto ds = parseCocoRelations(text, "bad.json");
  ASSERT_FALSE(ds);
  EXPECT_EQ(ds.error().field, c.field) << ds.error().what();
  EXPECT_THAT(ds.error().what(), HasSubstr(c.message));
  EXPECT_THAT(ds.error().what(), HasSubstr("bad.json"));
}

INSTANTIATE_TEST_SUITE_P(
    Fields, CocoBad,
    ::testing::Values(BadCase{"UnknownImage", "\"image_id\": 9, \"category_id\"", "\"image_id\": 8, \"category_id\"", "annotations[2].image_id", "names no image"},
                      BadCase{"UnknownCategory", "\"category_id\": 5", "\"category_id\": 4", "annotations[1].category_id", "names no category"},
                      BadCase{"ShortBox", "[1, 2, 3, 4]", "[1, 2, 3]", "annotations[2].bbox", "four numbers"},
                      BadCase{"NegativeBox", "[1, 2, 3, 4]", "[1, 2, -3, 4]", "annotations[2].bbox", "width"},
                      BadCase{"RepeatedBoxId", "\"id\": 102", "\"id\": 101", "annotations[2].id", "repeats the annotation id 101"},
                      BadCase{"RepeatedImageId", "\"id\": 9,", "\"id\": 7,", "images[1].id", "repeats the image id 7"},
                      BadCase{"RepeatedName", "\"name\": \"chair\"", "\"name\": \"person\"", "categories[1].name", "repeats the name"},
                      BadCase{"UnknownBox", "\"object_id\": 101", "\"object_id\": 555", "rel_annotations[0].object_id", "names no box"},
                      BadCase{"AcrossImages", "\"object_id\": 101", "\"object_id\": 102", "rel_annotations[0]", "two different images"},
                      BadCase{"WrongImage", "\"object_id\": 100, \"image_id\": 7", "\"object_id\": 100, \"image_id\": 9", "rel_annotations[1].image_id",
                              "is not the image of its boxes"},
                      BadCase{"UnknownPredicate", "\"predicate_id\": 2", "\"predicate_id\": 0", "rel_annotations[1].predicate_id", "rel_categories"},
                      BadCase{"HugeImage", "\"width\": 800", "\"width\": 8000000", "images[1].width", "1,000,000"},
                      BadCase{"BadScore", "\"iscrowd\": 0}]", "\"iscrowd\": 0, \"score\": 3}]", "annotations[2].score", "from 0 to 1"},
                      BadCase{"NoCategories", "\"categories\"", "\"kategories\"", "categories", "missing"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(CocoRelations, SyntaxErrorsSayWhere) {
  auto ds = parseCocoRelations("{\"images\": [\n{\"id\": 1,,}]}", "broken.json");
  ASSERT_FALSE(ds);
  EXPECT_THAT(ds.error().what(), HasSubstr("broken.json:2:"));
  auto list = parseCocoRelations("[1, 2]", "list.json");
  ASSERT_FALSE(list);
  EXPECT_THAT(list.error().what(), HasSubstr("is not a COCO object"));
}

TEST(CocoRelations, OgsggJsonIsNotTakenForCoco) {
  EXPECT_EQ(datasetFormatFor(test::repoPath("sample_data/teresa-like/teresa-like.json"))->name(), "ogsgg-json");
  EXPECT_FALSE(looksLikeCocoRelations(test::repoPath("sample_data/teresa-like/teresa-like-names.json")));
}

}  // namespace
}  // namespace ogsgg
