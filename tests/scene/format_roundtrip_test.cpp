// Every writable format: read -> write -> read gives an equal dataset (one parameterized test).

#include <filesystem>

#include <gtest/gtest.h>

#include "core/scene/formats/dataset_format.h"
#include "core/scene/formats/ogsgg_json.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

struct RoundTripCase {
  const char* name;
  const char* format;
  const char* file;  // output name inside the scratch folder
};

void PrintTo(const RoundTripCase& c, std::ostream* os) { *os << c.name; }

// A dataset every format can hold: 640x480 images, class names without clashing spellings.
Dataset sample() {
  Dataset ds;
  ds.classes = Vocabulary({"person", "chair", "table", "walking frame", "cup"});
  ds.predicates = Vocabulary({"sitting on", "on top of", "next to", "in front of"});
  SceneGraph a;
  a.id = "17";
  a.width = 640;
  a.height = 480;
  a.objects = {{0, {10, 20, 100, 300}}, {1, {50.5, 200.25, 120, 150}}, {2, {300, 250, 200, 120}}, {4, {320, 230, 25, 30}}, {1, {500, 210, 100, 170}}};
  a.triplets = {{0, 0, 1}, {3, 1, 2}, {1, 2, 2}, {2, 2, 1}, {4, 3, 2}};
  SceneGraph b;
  b.id = "18";
  b.width = 640;
  b.height = 480;
  b.objects = {{3, {1, 2, 3, 4}}, {0, {100, 100, 50, 200}}};
  b.triplets = {{1, 2, 0}};
  SceneGraph empty;
  empty.id = "19";
  empty.width = 640;
  empty.height = 480;
  empty.objects = {{2, {0, 0, 640, 480}}};
  ds.images = {a, b, empty};
  return ds;
}

void expectEqualDatasets(const Dataset& x, const Dataset& y) {
  EXPECT_EQ(x.classes, y.classes);
  EXPECT_EQ(x.predicates, y.predicates);
  ASSERT_EQ(x.images.size(), y.images.size());
  for (size_t i = 0; i < x.images.size(); ++i) {
    const SceneGraph &a = x.images[i], &b = y.images[i];
    EXPECT_EQ(a.id, b.id);
    EXPECT_EQ(a.width, b.width);
    EXPECT_EQ(a.height, b.height);
    ASSERT_EQ(a.objects.size(), b.objects.size());
    for (size_t k = 0; k < a.objects.size(); ++k) {
      EXPECT_EQ(a.objects[k].cls, b.objects[k].cls);
      EXPECT_NEAR(a.objects[k].box.x, b.objects[k].box.x, 1e-6);
      EXPECT_NEAR(a.objects[k].box.y, b.objects[k].box.y, 1e-6);
      EXPECT_NEAR(a.objects[k].box.w, b.objects[k].box.w, 1e-6);
      EXPECT_NEAR(a.objects[k].box.h, b.objects[k].box.h, 1e-6);
    }
    EXPECT_EQ(a.triplets, b.triplets);
  }
}

class FormatRoundTrip : public ::testing::TestWithParam<RoundTripCase> {};

TEST_P(FormatRoundTrip, ReadWriteReadIsEqual) {
  const RoundTripCase& c = GetParam();
  const std::string dir = test::scratchDir(std::string("roundtrip-") + c.name);
  const std::string first = dir + "/first/" + c.file, second = dir + "/second/" + c.file;
  std::filesystem::create_directories(dir + "/first");
  std::filesystem::create_directories(dir + "/second");
  ASSERT_TRUE(writeDataset(sample(), first, c.format));
  auto read1 = readDataset(first);
  ASSERT_TRUE(read1) << read1.error().what();
  expectEqualDatasets(*read1, sample());
  ASSERT_TRUE(writeDataset(*read1, second, c.format));
  auto read2 = readDataset(second);
  ASSERT_TRUE(read2) << read2.error().what();
  expectEqualDatasets(*read2, *read1);
  EXPECT_EQ(datasetFormatFor(first)->name(), c.format);
}

INSTANTIATE_TEST_SUITE_P(Writable, FormatRoundTrip,
                         ::testing::Values(RoundTripCase{"OgsggJson", "ogsgg-json", "set.json"},
                                           RoundTripCase{"OgsggJsonXz", "ogsgg-json", "set.json.xz"},
                                           RoundTripCase{"Teresa", "teresa", "teresa"},
                                           RoundTripCase{"SggCoco", "sgg-coco", "set.json"},
                                           RoundTripCase{"Psg", "psg", "psg.json"},
                                           RoundTripCase{"LabelStudio", "label-studio", "tasks.json"}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(Provenance, KeptByOgsggJsonAndLabelStudio) {
  Dataset ds = sample();
  ds.images[0].provenance = {"Ana \"the lead\" Ruiz", "2026-12-20T06:50:00Z"};
  ds.images[1].provenance = {"b@example.org", ""};
  const std::string dir = test::scratchDir("provenance");
  for (const char* format : {"ogsgg-json", "label-studio"}) {
    const std::string path = dir + "/" + format + ".json";
    ASSERT_TRUE(writeDataset(ds, path, format)) << format;
    auto back = readDataset(path);
    ASSERT_TRUE(back) << format << ": " << back.error().what();
    for (size_t i = 0; i < ds.images.size(); ++i) EXPECT_EQ(back->images[i].provenance, ds.images[i].provenance) << format << " image " << i;
  }
  // An image object with the fields an older reader does not know still reads; one that is not a string is named.
  const std::string names = writeOgsggJsonNames(ds);
  auto older = parseOgsggJson(R"([{"id": 1, "w": 10, "h": 10, "objs": [], "rels": [], "reviewed_by": "x", "annotated": "2026-01-01"}])", names, "d.json",
                              "d-names.json");
  ASSERT_TRUE(older) << older.error().what();
  EXPECT_EQ(older->images[0].provenance.time, "2026-01-01");
  auto bad = parseOgsggJson(R"([{"id": 1, "w": 10, "h": 10, "objs": [], "rels": [], "annotator": 7}])", names, "d.json", "d-names.json");
  ASSERT_FALSE(bad);
  EXPECT_NE(std::string(bad.error().what()).find("[0].annotator"), std::string::npos) << bad.error().what();
}

TEST(FormatRegistry, FiltersAndReadOnlyFormats) {
  EXPECT_EQ(datasetFileFilters(true), "og-sgg JSON (*.json *.json.xz);;SGG-Benchmark COCO with relations (*.json);;OpenPSG psg.json (*.json);;Label Studio JSON export (*.json);;TERESA folder (labels.txt)");
  EXPECT_NE(datasetFileFilters(false).find("VG-SGG"), std::string::npos);
  const DatasetFormat* vg = datasetFormatByName("vg-sgg");
  ASSERT_NE(vg, nullptr);
  EXPECT_FALSE(vg->canWrite());
  auto s = writeDataset(sample(), "/tmp/x.h5", "vg-sgg");
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("read-only"), std::string::npos);
  auto missing = readDataset("/nonexistent/set.json");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().what(), "/nonexistent/set.json: no such file or folder");
}

TEST(OgsggNames, ThePapersNamingIsFound) {
  const std::string dir = test::scratchDir("names");
  ASSERT_TRUE(writeOgsggJson(sample(), dir + "/teresa-test.json", dir + "/teresa-names.json"));
  EXPECT_EQ(defaultNamesPath(dir + "/teresa-test.json"), dir + "/teresa-names.json");
  auto ds = readDataset(dir + "/teresa-test.json");
  ASSERT_TRUE(ds) << ds.error().what();
  EXPECT_EQ(ds->images.size(), 3u);
}

}  // namespace
}  // namespace ogsgg
