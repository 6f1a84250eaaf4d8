// Detector class names and class maps, and a folder of images detected into a pre-annotated dataset.

#include "core/detect/detector_labels.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/detect/detect_images.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/image/image_codecs.h"
#include "tests/support/darknet_writer.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

TEST(ClassNames, OneALineAsCocoNames) {
  auto n = parseClassNames("person\r\nbicycle \ncar\n\n", "coco.names");
  ASSERT_TRUE(n) << n.error().what();
  EXPECT_EQ(*n, (std::vector<std::string>{"person", "bicycle", "car"}));
}

TEST(ClassNames, BadFilesNameTheLine) {
  auto n = parseClassNames("person\n\ncar\n", "x.names");
  ASSERT_FALSE(n);
  EXPECT_EQ(n.error().what(), "x.names:2: empty class name (class ids are line numbers, so a blank line would shift them)");
  n = parseClassNames("cup\nchair\ncup\n", "x.names");
  ASSERT_FALSE(n);
  EXPECT_EQ(n.error().what(), "x.names:3: repeats the class name \"cup\" of line 1");
  n = parseClassNames("a\x01" "b\n", "x.names");
  ASSERT_FALSE(n);
  EXPECT_THAT(n.error().what(), HasSubstr("x.names:1: class name \"a\\x01b\" is not plain UTF-8 text"));
  EXPECT_FALSE(parseClassNames("\n\n", "x.names"));
  EXPECT_THAT(readClassNames("/nonexistent.names").error().what(), HasSubstr("/nonexistent.names: no such file"));
}

TEST(DetectorLabels, ClassMapTurnsDetectorClassesIntoOntologyClasses) {
  auto map = parseNameMap("[teresa.class_map]\nperson = [\"person\"]\nfurniture = [\"chair\", \"couch\"]\n", "m.toml", "teresa", "class_map");
  ASSERT_TRUE(map) << map.error().what();
  auto l = DetectorLabels::fromMap(*map, {"person", "bicycle", "chair", "couch"});
  ASSERT_TRUE(l) << l.error().what();
  EXPECT_EQ(l->classes.names(), (std::vector<std::string>{"person", "furniture"}));
  EXPECT_EQ(l->classOf, (std::vector<int>{0, -1, 1, 1}));
  EXPECT_EQ(l->mappedCount(), 3);
  Vocabulary grown = l->classes;
  EXPECT_EQ(datasetClassOf(*l, 1, Unmapped::Drop, grown), -1);
  EXPECT_EQ(datasetClassOf(*l, 1, Unmapped::Keep, grown), 2);  // under the detector's name
  EXPECT_EQ(grown.name(2), "bicycle");
  EXPECT_EQ(datasetClassOf(*l, 3, Unmapped::Keep, grown), 1);
}

TEST(DetectorLabels, MapErrorsNameTheFileAndLine) {
  auto map = parseNameMap("[t.class_map]\nperson = [\"human\"]\nseat = [\"chair\"]\nfurniture = [\"chair\"]\n", "m.toml", "t", "class_map");
  ASSERT_TRUE(map);
  auto l = DetectorLabels::fromMap(*map, {"person", "chair"});
  ASSERT_FALSE(l);
  EXPECT_THAT(l.error().what(), HasSubstr("m.toml:4: [t.class_map] maps the detector class \"chair\" to both \"seat\" (line 3) and \"furniture\""));
  auto unknown = parseNameMap("[t.class_map]\nperson = [\"human\"]\n", "m.toml", "t", "class_map");
  ASSERT_TRUE(unknown);
  l = DetectorLabels::fromMap(*unknown, {"person"});
  ASSERT_FALSE(l);
  EXPECT_THAT(l.error().what(), HasSubstr("names detector classes the names file does not have: \"human\" (line 2)"));
}

// The one loader `ogsgg detect` and the studio use: no map file, the detector's names; a map file, its table.
TEST(DetectorLabels, LoadReadsTheClassMapWhenOneIsGiven) {
  const std::vector<std::string> names{"person", "chair"};
  auto plain = DetectorLabels::load(names, "", "teresa");
  ASSERT_TRUE(plain) << plain.error().what();
  EXPECT_EQ(plain->classes.names(), names);
  EXPECT_TRUE(plain->known(1));
  EXPECT_FALSE(plain->known(2));
  EXPECT_FALSE(plain->known(-1));
  const std::string dir = test::scratchDir("labels-load");
  test::writeFile(dir + "/m.toml", "[teresa.class_map]\nseat = [\"chair\"]\n");
  auto mapped = DetectorLabels::load(names, dir + "/m.toml", "teresa");
  ASSERT_TRUE(mapped) << mapped.error().what();
  EXPECT_EQ(mapped->classes.names(), (std::vector<std::string>{"seat"}));
  EXPECT_EQ(mapped->classFor(0), -1);
  EXPECT_EQ(mapped->classFor(1), 0);
  auto other = DetectorLabels::load(names, dir + "/m.toml", "robot");
  ASSERT_FALSE(other);
  EXPECT_THAT(other.error().what(), HasSubstr("m.toml"));
}

// Proposes the same boxes for every image: two of "person", one of "bicycle".
class FixedDetector : public ObjectDetector {
 public:
  const std::vector<std::string>& classNames() const override { return m_names; }
  Result<std::vector<Detection>> detect(const cv::Mat& bgr) override {
    ++calls;
    return std::vector<Detection>{{0, 0.9f, {1, 2, 10, 20}}, {1, 0.5f, {5, 5, 5, 5}}, {0, 0.4f, {0, 0, static_cast<double>(bgr.cols), 4}}};
  }
  int calls = 0;

 private:
  std::vector<std::string> m_names{"person", "bicycle"};
};

// Issue 28: ids are file names without the extension; two files of one id are refused, naming both, and
// "1" / "01" stay two ids through the written dataset (they were both written as the number 1).
// Issue 28: an image of more pixels than we decode is refused from its header (a PNG of a few bytes claiming
// 30,000 × 30,000 would decompress to 2.6 GB); ordinary images still read.
TEST(ImageFiles, HugeImagesAreRefusedFromTheirHeader) {
  const std::string dir = test::scratchDir("image-huge");
  auto be32 = [](uint32_t v) { return std::string{static_cast<char>(v >> 24), static_cast<char>(v >> 16), static_cast<char>(v >> 8), static_cast<char>(v)}; };
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + be32(13) + "IHDR" + be32(30000) + be32(30000) + std::string("\x08\x02\x00\x00\x00", 5) + be32(0);
  test::writeFile(dir + "/huge.png", png);
  auto r = readImageFile(dir + "/huge.png");
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error().what(), HasSubstr(dir + "/huge.png: is 30000 × 30000 pixels; images of at most 100 megapixels are read"));
  // JPEG: SOI, an APP0 segment, a fill byte, then SOF0 with 12,000 × 9,000.
  const std::string jpeg = std::string("\xFF\xD8\xFF\xE0\x00\x04\x00\x00\xFF\xFF\xC0\x00\x11\x08", 14) + "\x23\x28" "\x2E\xE0" + std::string(12, '\0');
  test::writeFile(dir + "/huge.jpg", jpeg);
  r = readImageFile(dir + "/huge.jpg");
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error().what(), HasSubstr("is 12000 × 9000 pixels"));
  auto small = encodePng(cv::Mat(30, 40, CV_8UC3, cv::Scalar(1, 2, 3)));
  ASSERT_TRUE(small);
  test::writeFile(dir + "/small.png", std::string(small->begin(), small->end()));
  auto ok = readImageFile(dir + "/small.png");
  ASSERT_TRUE(ok) << ok.error().what();
  EXPECT_EQ(ok->cols, 40);
}

TEST(DetectImages, OneIdPerImage) {
  const std::string dir = test::scratchDir("detect-ids");
  auto png = encodePng(cv::Mat(30, 40, CV_8UC3, cv::Scalar(1, 2, 3)));
  ASSERT_TRUE(png);
  for (const char* name : {"a.png", "a.jpg"}) test::writeFile(dir + "/" + name, std::string(png->begin(), png->end()));
  auto files = imageFilesIn(dir);
  ASSERT_TRUE(files);
  FixedDetector detector;
  const DetectorLabels labels = DetectorLabels::identity({"person", "bicycle"});
  auto clash = detectImages(detector, labels, *files, Unmapped::Drop);
  ASSERT_FALSE(clash);
  EXPECT_THAT(clash.error().what(), HasSubstr("has the image id \"a\" of " + dir + "/a.jpg too"));
  const std::string zeros = test::scratchDir("detect-zeros");
  for (const char* name : {"1.png", "01.png"}) test::writeFile(zeros + "/" + name, std::string(png->begin(), png->end()));
  files = imageFilesIn(zeros);
  ASSERT_TRUE(files);
  auto ds = detectImages(detector, labels, *files, Unmapped::Drop);
  ASSERT_TRUE(ds) << ds.error().what();
  ASSERT_TRUE(writeOgsggJson(*ds, zeros + "/out.json", zeros + "/out-names.json"));
  auto back = readOgsggJson(zeros + "/out.json", zeros + "/out-names.json");
  ASSERT_TRUE(back) << back.error().what();
  ASSERT_EQ(back->images.size(), 2u);
  EXPECT_NE(back->images[0].id, back->images[1].id);
  EXPECT_EQ(back->images[0].id + "," + back->images[1].id, ds->images[0].id + "," + ds->images[1].id);
}

TEST(DetectImages, AFolderBecomesAPreAnnotatedDataset) {
  const std::string dir = test::scratchDir("detect-images");
  for (const char* name : {"b.png", "a.png"}) {
    auto png = encodePng(cv::Mat(30, 40, CV_8UC3, cv::Scalar(1, 2, 3)));
    ASSERT_TRUE(png);
    test::writeFile(dir + "/" + name, std::string(png->begin(), png->end()));
  }
  test::writeFile(dir + "/notes.txt", "not an image");
  auto files = imageFilesIn(dir);
  ASSERT_TRUE(files) << files.error().what();
  ASSERT_EQ(files->size(), 2u);
  FixedDetector detector;
  const DetectorLabels labels = DetectorLabels::identity({"person", "bicycle"});
  DetectorLabels onlyPeople = labels;
  onlyPeople.classOf[1] = -1;
  size_t progressCalls = 0;
  auto ds = detectImages(detector, onlyPeople, *files, Unmapped::Drop, {0, [&](size_t, size_t) { return ++progressCalls > 0; }});
  ASSERT_TRUE(ds) << ds.error().what();
  ASSERT_EQ(ds->images.size(), 2u);
  EXPECT_EQ(ds->images[0].id, "a");
  EXPECT_EQ(ds->images[0].width, 40);
  ASSERT_EQ(ds->images[0].objects.size(), 2u);  // the bicycle dropped
  EXPECT_EQ(ds->images[0].objects[0].score, 0.9f);
  EXPECT_EQ(ds->images[0].objects[1].box, (Box{0, 0, 40, 4}));
  EXPECT_TRUE(ds->images[0].triplets.empty());
  EXPECT_EQ(progressCalls, 2u);
  ds = detectImages(detector, onlyPeople, *files, Unmapped::Keep);
  ASSERT_TRUE(ds);
  EXPECT_EQ(ds->images[0].objects.size(), 3u);
  EXPECT_EQ(ds->classes.names(), (std::vector<std::string>{"person", "bicycle"}));
  // Cancelled after the first image.
  detector.calls = 0;
  ds = detectImages(detector, labels, *files, Unmapped::Drop, {0, [](size_t done, size_t) { return done < 1; }});
  ASSERT_FALSE(ds);
  EXPECT_TRUE(ds.error().cancelled);
  EXPECT_EQ(detector.calls, 1);
  EXPECT_FALSE(imageFilesIn(dir + "/notes.txt"));
  EXPECT_THAT(imageFilesIn(test::scratchDir("detect-empty")).error().what(), HasSubstr("holds no images"));
}

}  // namespace
}  // namespace ogsgg
