// VG-SGG: a fixture written here through the HDF5 API in DESIGN.md's layout, read back.

#include <filesystem>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <hdf5.h>

#include "core/scene/formats/vgsgg_h5.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

template <typename T>
void writeArray(hid_t file, const char* name, const std::vector<T>& data, std::vector<hsize_t> dims, hid_t type) {
  const hid_t space = H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr);
  const hid_t ds = H5Dcreate2(file, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data());
  H5Dclose(ds);
  H5Sclose(space);
}

struct Fixture {
  // Three h5 rows: image 10 (train, 2 boxes, 1 relation), image 11 (train, 1 box, no relationships),
  // image 12 (test, 2 boxes, one crossing the border). image_data.json also lists 1592, which VG-SGG drops.
  std::vector<int> split{0, 0, 2}, firstBox{0, 2, 3}, lastBox{1, 2, 4}, firstRel{0, -1, 1}, lastRel{0, -1, 1};
  std::vector<int> labels{1, 3, 2, 3, 1};
  std::vector<int> boxes{
      100, 200, 50, 100,  // image 10 (800x600: scale 800/1024)
      300, 400, 100, 60,  //
      512, 512, 200, 200, // image 11 (1024x768: scale 1)
      50, 50, 40, 40,     // image 12 (512x256: scale 0.5)
      1000, 400, 100, 80, //   crosses the right border: x from 475 to 525 in a 512-wide image
  };
  std::vector<int> rels{0, 1, 4, 3};
  std::vector<int> preds{2, 1};

  std::string write(const std::string& dir) const {
    const std::string h5 = dir + "/VG-SGG.h5";
    const hid_t f = H5Fcreate(h5.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    writeArray(f, "split", split, {split.size()}, H5T_NATIVE_INT);
    writeArray(f, "img_to_first_box", firstBox, {firstBox.size()}, H5T_NATIVE_INT);
    writeArray(f, "img_to_last_box", lastBox, {lastBox.size()}, H5T_NATIVE_INT);
    writeArray(f, "img_to_first_rel", firstRel, {firstRel.size()}, H5T_NATIVE_INT);
    writeArray(f, "img_to_last_rel", lastRel, {lastRel.size()}, H5T_NATIVE_INT);
    writeArray(f, "labels", labels, {labels.size(), 1}, H5T_NATIVE_INT);
    writeArray(f, "boxes_1024", boxes, {boxes.size() / 4, 4}, H5T_NATIVE_INT);
    writeArray(f, "relationships", rels, {rels.size() / 2, 2}, H5T_NATIVE_INT);
    writeArray(f, "predicates", preds, {preds.size(), 1}, H5T_NATIVE_INT);
    H5Fclose(f);
    std::ofstream(dir + "/VG-SGG-dicts.json") << R"({"idx_to_label": {"1": "man", "2": "chair", "3": "table"},
                                                    "idx_to_predicate": {"1": "near", "2": "sitting on"}})";
    std::ofstream(dir + "/image_data.json") << R"([{"image_id": 10, "width": 800, "height": 600, "url": "x"},
                                                   {"image_id": 1592, "width": 10, "height": 10, "url": "x"},
                                                   {"image_id": 11, "width": 1024, "height": 768, "url": "x"},
                                                   {"image_id": 12, "width": 512, "height": 256, "url": "x"}])";
    return h5;
  }
};

TEST(VgSgg, ReadsTheTrainSplit) {
  const std::string dir = test::scratchDir("vgsgg-train");
  const std::string h5 = Fixture().write(dir);
  VgSggReport report;
  auto ds = readVgSgg(h5, {}, &report);
  ASSERT_TRUE(ds) << ds.error().what();
  EXPECT_EQ(ds->classes.names(), (std::vector<std::string>{"man", "chair", "table"}));
  EXPECT_EQ(ds->predicates.names(), (std::vector<std::string>{"near", "sitting on"}));
  ASSERT_EQ(ds->images.size(), 2u);
  EXPECT_EQ(report.droppedImageIds, std::vector<long long>{1592});
  EXPECT_EQ(report.imagesOtherSplit, 1u);
  const SceneGraph& a = ds->images[0];
  EXPECT_EQ(a.id, "10");
  EXPECT_EQ(a.width, 800);
  ASSERT_EQ(a.objects.size(), 2u);
  EXPECT_EQ(a.objects[0].cls, 0);  // labels are 1-based
  EXPECT_EQ(a.objects[1].cls, 2);
  const double s = 800.0 / 1024;
  EXPECT_DOUBLE_EQ(a.objects[0].box.x, 75 * s);
  EXPECT_DOUBLE_EQ(a.objects[0].box.y, 150 * s);
  EXPECT_DOUBLE_EQ(a.objects[0].box.w, 50 * s);
  EXPECT_DOUBLE_EQ(a.objects[0].box.h, 100 * s);
  EXPECT_EQ(a.triplets, (std::vector<Triplet>{{0, 1, 1}}));  // predicate 2 -> "sitting on"
  EXPECT_TRUE(ds->images[1].triplets.empty());               // an image without relationships
  EXPECT_EQ(ds->images[1].objects.size(), 1u);
}

TEST(VgSgg, TestSplitClampsBoxesToTheImage) {
  const std::string dir = test::scratchDir("vgsgg-test");
  const std::string h5 = Fixture().write(dir);
  DatasetReadOptions o;
  o.split = DatasetSplit::Test;
  VgSggReport report;
  auto ds = readVgSgg(h5, o, &report);
  ASSERT_TRUE(ds) << ds.error().what();
  ASSERT_EQ(ds->images.size(), 1u);
  const SceneGraph& g = ds->images[0];
  EXPECT_EQ(g.id, "12");
  EXPECT_EQ(report.boxesClamped, 1u);
  EXPECT_DOUBLE_EQ(g.objects[1].box.x, 475);
  EXPECT_DOUBLE_EQ(g.objects[1].box.w, 512 - 475);  // clamped at the border
  EXPECT_DOUBLE_EQ(g.objects[1].box.y, 180);
  EXPECT_DOUBLE_EQ(g.objects[1].box.h, 40);
  EXPECT_EQ(g.triplets, (std::vector<Triplet>{{1, 0, 0}}));  // global boxes 4, 3 -> local 1, 0
  o.split = DatasetSplit::All;
  auto all = readVgSgg(h5, o);
  ASSERT_TRUE(all);
  EXPECT_EQ(all->images.size(), 3u);
}

struct BadVg {
  const char* name;
  void (*change)(Fixture&);
  const char* expected;
};
void PrintTo(const BadVg& c, std::ostream* os) { *os << c.name; }

class VgSggBad : public ::testing::TestWithParam<BadVg> {};

TEST_P(VgSggBad, RejectedWithAReason) {
  Fixture f;
  GetParam().change(f);
  const std::string dir = test::scratchDir(std::string("vgsgg-bad-") + GetParam().name);
  DatasetReadOptions o;
  o.split = DatasetSplit::All;
  auto ds = readVgSgg(f.write(dir), o);
  ASSERT_FALSE(ds);
  EXPECT_THAT(ds.error().what(), HasSubstr(GetParam().expected));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, VgSggBad,
    ::testing::Values(
        BadVg{"LabelZero", [](Fixture& f) { f.labels[1] = 0; }, "labels[1] = 0 is outside 1..3"},
        BadVg{"PredicateOutOfRange", [](Fixture& f) { f.preds[0] = 9; }, "predicates[0] = 9 is outside 1..2"},
        BadVg{"RelationOutsideImage", [](Fixture& f) { f.rels[1] = 2; }, "relationships[0] refers to boxes 0, 2 outside the image's boxes 0..1"},
        BadVg{"EmptyBox", [](Fixture& f) { f.boxes[2] = 0; }, "boxes_1024[0] has a negative or empty size"},
        BadVg{"NegativeBox", [](Fixture& f) { f.boxes[3] = -5; }, "boxes_1024[0] has a negative or empty size"},
        BadVg{"MismatchedLengths", [](Fixture& f) { f.preds.push_back(1); }, "dataset \"predicates\" has 3 rows, expected 2"},
        BadVg{"BadBoxRange", [](Fixture& f) { f.lastBox[0] = 9; }, "is not a range of the 5 boxes"},
        BadVg{"ImageCountMismatch", [](Fixture& f) { f.split.push_back(0); f.firstBox.push_back(-1); f.lastBox.push_back(-1);
                                                     f.firstRel.push_back(-1); f.lastRel.push_back(-1); },
              "image_data.json: has 3 images after dropping the VG-SGG exclusions"}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(VgSgg, NotHdf5) {
  const std::string dir = test::scratchDir("vgsgg-not");
  Fixture().write(dir);
  std::ofstream(dir + "/VG-SGG.h5") << "not hdf5";
  auto ds = readVgSgg(dir + "/VG-SGG.h5", {});
  ASSERT_FALSE(ds);
  EXPECT_THAT(ds.error().what(), HasSubstr("VG-SGG.h5: is not an HDF5 file"));
}

}  // namespace
}  // namespace ogsgg
