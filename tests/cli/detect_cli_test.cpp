// `ogsgg detect` end to end: a Darknet YOLO written here, run by OpenCV dnn over the sample images, the
// proposals written as an og-sgg JSON dataset the rest of the tools read; clear errors for bad inputs.

#include <algorithm>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/scene/formats/ogsgg_json.h"
#include "tests/support/cli_run.h"
#include "tests/support/darknet_writer.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

struct Detector {
  std::string cfg, weights, names, map;
};

// Every cell of a 4 × 4 grid proposes an 8 × 8 box (of a 32 × 32 input) of class "human", confidence σ(4)·σ(3).
Detector writeDetector(const std::string& dir) {
  test::DarknetYolo net;
  net.biases = {0, 0, 0, 0, 4, 3, /**/ 0, 0, 0, 0, 2, 3, /**/ 0, 0, 0, 0, -6, 3};
  Detector d{dir + "/tiny.cfg", dir + "/tiny.weights", dir + "/tiny.names", dir + "/map.toml"};
  test::writeFile(d.cfg, net.cfg());
  test::writeFile(d.weights, net.weights());
  test::writeFile(d.names, "human\n");
  test::writeFile(d.map, "[teresa.class_map]\nperson = [\"human\"]\n");
  return d;
}

TEST(DetectCli, SampleImagesBecomeAPreAnnotatedDataset) {
  const std::string dir = test::scratchDir("detect-cli");
  const Detector d = writeDetector(dir);
  const auto r = test::ogsgg("detect --detector " + d.cfg + " --weights " + d.weights + " --names " + d.names + " --class-map " + d.map +
                             " --images " + test::repoPath("sample_data/teresa-like/images") + " -o " + dir + "/proposals.json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("25 images, 400 proposals (darknet head, input 32x32, 1 of 1 detector classes mapped)"));
  EXPECT_THAT(r.out, HasSubstr("images/s"));
  auto ds = readOgsggJson(dir + "/proposals.json", dir + "/proposals-names.json");
  ASSERT_TRUE(ds) << ds.error().what();
  ASSERT_EQ(ds->images.size(), 25u);
  EXPECT_EQ(ds->classes.names(), (std::vector<std::string>{"person"}));
  const SceneGraph& g = ds->images.front();
  EXPECT_EQ(g.width, 640);
  EXPECT_EQ(g.height, 480);
  ASSERT_EQ(g.objects.size(), 16u);
  for (const SceneObject& o : g.objects) {
    ASSERT_TRUE(o.score.has_value());
    EXPECT_NEAR(*o.score, 0.9355, 1e-3);
    EXPECT_GE(o.box.x, 0);
    EXPECT_LE(o.box.x + o.box.w, 640.001);
  }
  EXPECT_TRUE(g.triplets.empty());
}

TEST(DetectCli, ClearErrors) {
  const std::string dir = test::scratchDir("detect-cli-errors");
  const Detector d = writeDetector(dir);
  const std::string images = " --images " + test::repoPath("sample_data/teresa-like/images") + " -o " + dir + "/out.json";
  auto r = test::ogsgg("detect --detector " + d.cfg + " --weights " + dir + "/missing.weights --names " + d.names + images);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr(dir + "/missing.weights: no such file"));
  test::writeFile(dir + "/two.names", "human\nrobot\n");
  r = test::ogsgg("detect --detector " + d.cfg + " --weights " + d.weights + " --names " + dir + "/two.names" + images);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("does not have 5 + 2 columns"));
  test::writeFile(dir + "/bad-map.toml", "[teresa.class_map]\nperson = [\"humanoid\"]\n");
  r = test::ogsgg("detect --detector " + d.cfg + " --weights " + d.weights + " --names " + d.names + " --class-map " + dir + "/bad-map.toml" + images);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("names detector classes the names file does not have: \"humanoid\" (line 2)"));
  r = test::ogsgg("detect --detector " + d.cfg + " --weights " + d.weights + " --names " + d.names + " --images " + dir + " -o " + dir + "/out.json");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("holds no images"));
  r = test::ogsgg("detect --detector " + d.cfg + " --weights " + d.weights + " --names " + d.names + " --size 30" + images);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("multiples of 32"));
  // Hostile files: a device as the names, a folder as the network, a .cfg that is not one, a layer too big to allocate.
  r = test::ogsgg("detect --detector " + d.cfg + " --weights " + d.weights + " --names /dev/zero" + images);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("/dev/zero: is a device, FIFO or socket"));
  std::filesystem::create_directories(dir + "/folder.cfg");
  r = test::ogsgg("detect --detector " + dir + "/folder.cfg --weights " + d.weights + " --names " + d.names + images);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr(dir + "/folder.cfg: "));
  test::writeFile(dir + "/junk.cfg", "[net]\nwidth=32\nheight=32\n[convolutional]\nfilters=zebra\n");
  r = test::ogsgg("detect --detector " + dir + "/junk.cfg --weights " + d.weights + " --names " + d.names + images);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr(dir + "/junk.cfg"));
  test::writeFile(dir + "/huge.cfg", "[net]\nwidth=32\nheight=32\nchannels=3\n[convolutional]\nfilters=2000000000\nsize=9\nstride=1\n[yolo]\nclasses=1\n");
  r = test::ogsgg("detect --detector " + dir + "/huge.cfg --weights " + d.weights + " --names " + d.names + images);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr(dir + "/huge.cfg"));
  // The names file may not be the dataset itself (it overwrote itself: issue 28).
  r = test::ogsgg("detect --detector " + d.cfg + " --weights " + d.weights + " --names " + d.names + images + " --names-out " + dir + "/./out.json");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("--names-out: " + dir + "/./out.json is the dataset's own file"));
}

// SGDet beside predicate detection. On the annotated boxes themselves SGDet is predicate detection with every
// predicate of a pair kept (k = P) and recall over |GT|; on boxes moved off their objects nothing matches.
TEST(EvaluateDetectionsCli, OnTheAnnotatedBoxesSgdetIsPredicateDetection) {
  const std::string dir = test::scratchDir("evaluate-detections");
  const std::string sample = test::repoPath("sample_data/teresa-like/teresa-like.json");
  auto ds = readOgsggJson(sample, test::repoPath("sample_data/teresa-like/teresa-like-names.json"));
  ASSERT_TRUE(ds) << ds.error().what();
  Dataset same = *ds, moved = *ds;
  for (Dataset* d : {&same, &moved})
    for (SceneGraph& g : d->images) {
      g.triplets.clear();
      for (SceneObject& o : g.objects) {
        o.score = 0.9f;
        if (d == &moved) o.box.x += 0.7 * o.box.w;  // IoU 0.18
      }
    }
  ASSERT_TRUE(writeOgsggJson(same, dir + "/same.json", dir + "/same-names.json"));
  ASSERT_TRUE(writeOgsggJson(moved, dir + "/moved.json", dir + "/moved-names.json"));
  const std::string common = "evaluate --ontology " + test::repoPath("ontologies/teresa.owl") + " --test " + sample + " --model " +
                             test::repoPath("resources/models/embedded.safetensors") + " --k P --divisor gt --K 20,50 ";
  for (const std::string name : {"same", "moved"}) {
    const auto r = test::ogsgg(common + "--detections " + dir + "/" + name + ".json -o " + dir + "/" + name + "-report.json");
    ASSERT_EQ(r.code, 0) << r.out;
    EXPECT_THAT(r.out, HasSubstr("SGDet: the detector's boxes, k = "));
    std::ifstream in(dir + "/" + name + "-report.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    ASSERT_TRUE(j.contains("sgdet")) << j.dump();
    EXPECT_EQ(j["sgdet"]["images"], 25);
    EXPECT_EQ(j["sgdet"]["images_without_detections"], 0);
    ASSERT_EQ(j["sgdet"]["rows"].size(), j["rows"].size());
    for (size_t level = 0; level < j["rows"].size(); ++level)
      for (const auto& m : j["rows"][level]["metrics"]) {
        if (m["k"] == 1) continue;
        const int K = m["K"];
        double sgdet = -1;
        for (const auto& s : j["sgdet"]["rows"][level]["metrics"])
          if (s["K"] == K) sgdet = s["R"];
        if (name == "same") EXPECT_NEAR(sgdet, m["R"].get<double>(), 1e-9) << j["rows"][level]["post"] << " @" << K;
        else EXPECT_EQ(sgdet, 0.0);
        if (name == "same") EXPECT_GT(sgdet, 0.3);
      }
  }
  // A score file has no boxes to run on again: SGDet needs the model.
  const auto r = test::ogsgg("evaluate --ontology " + test::repoPath("ontologies/teresa.owl") + " --test " + sample + " --scores " + dir +
                             "/none.zip --detections " + dir + "/same.json");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("--detections needs --model"));
}

// 2,000 detections in one image took 44 s (4 million pairs scored): each image keeps its 80 most confident
// detections, and the report says how many images had more. An image of more boxes than --max-objects is an error.
TEST(EvaluateDetectionsCli, ThousandsOfDetectionsAreCutToTheMostConfident) {
  const std::string dir = test::scratchDir("evaluate-many-detections");
  const std::string sample = test::repoPath("sample_data/teresa-like/teresa-like.json");
  auto ds = readOgsggJson(sample, test::repoPath("sample_data/teresa-like/teresa-like-names.json"));
  ASSERT_TRUE(ds) << ds.error().what();
  Dataset crowded = *ds;
  for (SceneGraph& g : crowded.images) {
    g.triplets.clear();
    for (SceneObject& o : g.objects) o.score = 0.9f;
  }
  SceneGraph& first = crowded.images.front();
  const size_t annotated = first.objects.size();
  for (int i = 0; first.objects.size() < 2000; ++i)
    first.objects.push_back({i % crowded.classes.size(), {static_cast<double>(i % 600), static_cast<double>(i % 440), 20, 30}, 0.1f + 0.0001f * (i % 1000)});
  ASSERT_TRUE(writeOgsggJson(crowded, dir + "/crowded.json", dir + "/crowded-names.json"));
  const std::string common = "evaluate --ontology " + test::repoPath("ontologies/teresa.owl") + " --test " + sample + " --model " +
                             test::repoPath("resources/models/embedded.safetensors") + " --detections " + dir + "/crowded.json ";
  auto r = test::ogsgg(common + "-o " + dir + "/report.json");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_THAT(r.out, HasSubstr("at most 80 detections per image, the most confident (1 image had more)"));
  std::ifstream in(dir + "/report.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["sgdet"]["max_detections"], 80);
  EXPECT_EQ(j["sgdet"]["images_trimmed"], 1);
  EXPECT_GT(annotated, 10u);
  r = test::ogsgg(common + "--max-detections 10");
  ASSERT_EQ(r.code, 0) << r.out;
  const auto over = std::count_if(crowded.images.begin(), crowded.images.end(), [](const SceneGraph& g) { return g.objects.size() > 10; });
  EXPECT_GT(over, 1);
  EXPECT_THAT(r.out, HasSubstr("at most 10 detections per image, the most confident (" + std::to_string(over) + " images had more)"));
  // Scoring every pair of 2,000 boxes is refused with the image, its pairs and the limit.
  r = test::ogsgg("predict --model " + test::repoPath("resources/models/embedded.safetensors") + " --test " + dir + "/crowded.json -o " + dir +
                  "/s.zip");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("has 2000 objects, 3998000 pairs to score: more than the limit of 500 objects (249500 pairs)"));
  r = test::ogsgg("predict --model " + test::repoPath("resources/models/embedded.safetensors") + " --test " + sample + " --max-objects 5 -o " +
                  dir + "/s.zip");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("raise the limit to score it"));
}

}  // namespace
}  // namespace ogsgg
