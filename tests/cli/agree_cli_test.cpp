// `ogsgg agree` and `ogsgg merge` as a team runs them: two synthetic annotators of the same 300 scenes with
// independent, known noise (the measured triplet F1 and α against what the noise predicts), a second annotator who
// only restates facts (implied-aware agreement above literal), and a Label Studio export as Label Studio writes it
// (several annotations a task with completed_by, per-region choices sharing a rectangle's id, percent of a large
// image, a task with one annotator), scored with numbers computed here from the file's own values.

#include <cmath>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/curate/annotation_noise.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/synth/scene_generator.h"
#include "core/util/atomic_file.h"
#include "core/util/text.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

nlohmann::json agreeJson(const std::string& args, const std::string& out) {
  const test::CliRun r = test::ogsgg("agree --ontology " + test::repoPath("ontologies/teresa.owl") + " " + args + " -o " + out);
  EXPECT_EQ(r.code, 0) << r.out;
  std::string text;
  EXPECT_TRUE(readFile(out, text)) << r.out;
  return nlohmann::json::parse(text);
}

size_t countOf(const NoiseManifest& m, InjectedError::Kind k) {
  size_t n = 0;
  for (const InjectedError& e : m.errors) n += e.kind == k;
  return n;
}

TEST(AgreeCli, IndependentNoiseGivesThePredictedAgreement) {
  const std::string dir = test::scratchDir("cli-agree-noise");
  auto onto = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  ASSERT_TRUE(onto);
  const Dataset clean = synth::SceneGenerator(synth::Profile::TeresaLike, 12).dataset(300);
  size_t T = 0;
  for (const SceneGraph& g : clean.images) T += g.triplets.size();
  Dataset a = clean, b = clean;
  const NoiseRates rates{0.05, 0.03, 0.10, 0.01};
  const NoiseManifest ma = injectNoise(a, *onto, rates, 1), mb = injectNoise(b, *onto, rates, 2);
  ASSERT_TRUE(writeOgsggJson(a, dir + "/A.json", dir + "/A-names.json"));
  ASSERT_TRUE(writeOgsggJson(b, dir + "/B.json", dir + "/B-names.json"));
  const nlohmann::json r = agreeJson(dir + "/A.json " + dir + "/B.json", dir + "/agree.json");
  // Prediction: a clean triplet survives an annotator's noise with probability 1 − e (e: the share the manifest
  // changed or dropped); independent noise keeps it in both with (1 − e_A)(1 − e_B). A wrong or reversed triplet is
  // almost never the other's same mistake. So agreed ≈ T (1 − e_A)(1 − e_B), F1 = 2 · agreed / (|A| + |B|).
  auto changed = [&](const NoiseManifest& m) {
    return static_cast<double>(countOf(m, InjectedError::Kind::WrongPredicate) + countOf(m, InjectedError::Kind::Reversed) +
                               countOf(m, InjectedError::Kind::Missing)) / static_cast<double>(T);
  };
  const double agreed = static_cast<double>(T) * (1 - changed(ma)) * (1 - changed(mb));
  const double sizeA = static_cast<double>(T - countOf(ma, InjectedError::Kind::Missing));
  const double sizeB = static_cast<double>(T - countOf(mb, InjectedError::Kind::Missing));
  const double f1 = 2 * agreed / (sizeA + sizeB);
  const nlohmann::json& pair = r["pairs"][0];
  EXPECT_EQ(pair["triplets_a"].get<double>(), sizeA);
  EXPECT_NEAR(pair["triplet_f1"].get<double>(), f1, 0.01) << "predicted " << f1;
  // α over N candidate units with two judges: a units both state, d one of them, the rest neither:
  // n₁ = 2a + d, n₀ = 2(N − a − d) + d, D_o ∝ 2d, D_e ∝ 2 n₀ n₁: α = 1 − (2N − 1) d / (n₀ n₁).
  const double N = r["alpha"]["units"].get<double>(), d = sizeA + sizeB - 2 * agreed;
  const double n1 = 2 * agreed + d, n0 = 2 * (N - agreed - d) + d;
  const double alpha = 1 - (2 * N - 1) * d / (n0 * n1);
  EXPECT_NEAR(r["alpha"]["literal"].get<double>(), alpha, 0.01) << "predicted " << alpha;
  // Boxes: the duplicates are the boxes without a counterpart (but where both annotators doubled the same box, the
  // two copies match each other): F1 ≈ 2 n / (2 n + dup_A + dup_B), n the clean boxes.
  double n = 0;
  for (const SceneGraph& g : clean.images) n += static_cast<double>(g.objects.size());
  const double dupA = static_cast<double>(countOf(ma, InjectedError::Kind::DuplicateBox)), dupB = static_cast<double>(countOf(mb, InjectedError::Kind::DuplicateBox));
  EXPECT_NEAR(pair["box_f1"].get<double>(), 2 * n / (2 * n + dupA + dupB), 0.002);
  EXPECT_GE(pair["matched"].get<double>(), n);
  RecordProperty("predicted_f1", std::to_string(f1));
  RecordProperty("measured_f1", pair["triplet_f1"].dump());
  RecordProperty("predicted_alpha", std::to_string(alpha));
  RecordProperty("measured_alpha", r["alpha"]["literal"].dump());
}

TEST(AgreeCli, RestatedFactsAgreeWhenImpliedCounts) {
  const std::string dir = test::scratchDir("cli-agree-restated");
  auto onto = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  ASSERT_TRUE(onto);
  const Dataset clean = synth::SceneGenerator(synth::Profile::TeresaLike, 13).dataset(300);
  Dataset b = clean;
  const size_t restated = restateTriplets(b, *onto, 0.4, 3);
  ASSERT_GT(restated, 100u);
  ASSERT_TRUE(writeOgsggJson(clean, dir + "/A.json", dir + "/A-names.json"));
  ASSERT_TRUE(writeOgsggJson(b, dir + "/B.json", dir + "/B-names.json"));
  const nlohmann::json r = agreeJson(dir + "/A.json " + dir + "/B.json", dir + "/agree.json");
  const nlohmann::json& pair = r["pairs"][0];
  // Literally, the restated ones differ; implied-aware, the two say the same: F1 1 and α 1.
  EXPECT_LT(pair["triplet_f1"].get<double>(), 0.9);
  EXPECT_DOUBLE_EQ(pair["implied_triplet_f1"].get<double>(), 1.0);
  EXPECT_LT(r["alpha"]["literal"].get<double>(), 0.9);
  EXPECT_DOUBLE_EQ(r["alpha"]["implied"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(r["alpha"]["graded"].get<double>(), 1.0);
  // Restated: 2 × restated literal units differ (A's form, B's form) of T + restated stated ones.
  size_t T = 0;
  for (const SceneGraph& g : clean.images) T += g.triplets.size();
  EXPECT_EQ(pair["agreed_a"].get<size_t>(), T - restated);
}

// A Label Studio export as Label Studio writes it (fields as in its JSON export; values chosen here).
constexpr const char* kExport = R"([
 {"id": 1, "data": {"image": "/data/upload/1/2b3c4d5e-kitchen.jpg"}, "annotations": [
   {"id": 11, "completed_by": 1, "result": [
     {"id": "a1", "type": "rectanglelabels", "from_name": "label", "to_name": "image", "original_width": 4032, "original_height": 3024,
      "image_rotation": 0, "value": {"x": 10, "y": 20, "width": 25, "height": 50, "rotation": 0, "rectanglelabels": ["person"]}},
     {"id": "a1", "type": "choices", "from_name": "occluded", "to_name": "image", "value": {"choices": ["no"]}},
     {"id": "a2", "type": "rectanglelabels", "from_name": "label", "to_name": "image", "original_width": 4032, "original_height": 3024,
      "image_rotation": 0, "value": {"x": 40, "y": 40, "width": 30, "height": 40, "rotation": 0, "rectanglelabels": ["chair"]}},
     {"id": "a3", "type": "rectanglelabels", "from_name": "label", "to_name": "image", "original_width": 4032, "original_height": 3024,
      "image_rotation": 0, "value": {"x": 75, "y": 10, "width": 20, "height": 20, "rotation": 0, "rectanglelabels": ["cup"]}},
     {"from_id": "a1", "to_id": "a2", "type": "relation", "direction": "right", "labels": ["sitting on"]},
     {"from_id": "a3", "to_id": "a2", "type": "relation", "direction": "right", "labels": ["next to"]}]},
   {"id": 12, "completed_by": {"id": 2, "email": "b@example.org"}, "result": [
     {"id": "b1", "type": "rectanglelabels", "from_name": "label", "to_name": "image", "original_width": 4032, "original_height": 3024,
      "image_rotation": 0, "value": {"x": 11, "y": 20, "width": 25, "height": 50, "rotation": 0, "rectanglelabels": ["person"]}},
     {"id": "b2", "type": "rectanglelabels", "from_name": "label", "to_name": "image", "original_width": 4032, "original_height": 3024,
      "image_rotation": 0, "value": {"x": 40, "y": 42, "width": 30, "height": 40, "rotation": 0, "rectanglelabels": ["chair"]}},
     {"id": "b2", "type": "choices", "from_name": "occluded", "to_name": "image", "value": {"choices": ["yes"]}},
     {"from_id": "b1", "to_id": "b2", "type": "relation", "direction": "right", "labels": ["sitting on"]}]}]},
 {"id": 2, "data": {"image": "/data/upload/1/9f8e7d6c-hall.jpg"}, "annotations": [
   {"id": 21, "completed_by": 1, "result": [
     {"id": "c1", "type": "rectanglelabels", "from_name": "label", "to_name": "image", "original_width": 1000, "original_height": 800,
      "value": {"x": 5, "y": 5, "width": 10, "height": 10, "rotation": 0, "rectanglelabels": ["door"]}}]}]}
])";

TEST(AgreeCli, LabelStudioExportWithSeveralAnnotators) {
  const std::string dir = test::scratchDir("cli-agree-label-studio");
  ASSERT_TRUE(writeFileAtomic(dir + "/export.json", kExport));
  const nlohmann::json r = agreeJson(dir + "/export.json", dir + "/agree.json");
  ASSERT_EQ(r["annotators"], nlohmann::json({"1", "b@example.org"}));
  EXPECT_EQ(r["images"], 1);
  EXPECT_EQ(r["single_annotator_images"], 1);  // the hall, annotated by 1 only
  const nlohmann::json& p = r["pairs"][0];
  // Boxes in pixels: person A x 403.2..1411.2, B 443.52..1451.52 (y 604.8..2116.8 both): IoU = 967.68 / 1048.32.
  // Chair A y 1209.6..2419.2, B 1270.08..2479.68 (x same): IoU = 1149.12 / 1270.08. The cup: A only.
  const double person = (1411.2 - 443.52) / (1451.52 - 403.2), chair = (2419.2 - 1270.08) / (2479.68 - 1209.6);
  EXPECT_EQ(p["matched"], 2);
  EXPECT_NEAR(p["box_f1"].get<double>(), 2.0 * 2 / (3 + 2), 1e-12);
  EXPECT_NEAR(p["mean_iou"].get<double>(), (person + chair) / 2, 1e-9);
  // Triplets: A {person sitting on chair, cup next to chair}, B {person sitting on chair}: P = 1, R = 1/2, F1 = 2/3.
  EXPECT_NEAR(p["triplet_f1"].get<double>(), 2.0 / 3, 1e-12);
  // merge --policy union keeps the cup and both triplets; majority of two keeps only what both drew and said.
  const std::string onto = test::repoPath("ontologies/teresa.owl");
  const test::CliRun u = test::ogsgg("merge --ontology " + onto + " " + dir + "/export.json --policy union -o " + dir + "/union.json --conflicts " + dir +
                                     "/conflicts.json");
  ASSERT_EQ(u.code, 0) << u.out;
  EXPECT_THAT(u.out, HasSubstr("| kitchen | box | cup 1 |"));
  auto merged = readOgsggJson(dir + "/union.json", dir + "/union-names.json");
  ASSERT_TRUE(merged) << merged.error().what();
  ASSERT_EQ(merged->images.size(), 2u);
  EXPECT_EQ(merged->images[0].objects.size(), 3u);
  EXPECT_EQ(merged->images[0].triplets.size(), 2u);
  EXPECT_NEAR(merged->images[0].objects[0].box.x, (403.2 + 443.52) / 2, 1e-9);  // the mean of the two boxes
  std::string text;
  ASSERT_TRUE(readFile(dir + "/conflicts.json", text));
  const nlohmann::json conflicts = nlohmann::json::parse(text);
  EXPECT_EQ(conflicts["policy"], "union");
  EXPECT_EQ(conflicts["conflicts"].size(), 3u);  // the cup, "cup next to chair", and the hall only one annotated
  EXPECT_EQ(conflicts["conflicts"][2]["what"], "image");
  EXPECT_EQ(conflicts["conflicts"][2]["decision"], "kept as 1's, the only annotation of it");
  const test::CliRun m = test::ogsgg("merge --ontology " + onto + " " + dir + "/export.json -o " + dir + "/majority.json");
  ASSERT_EQ(m.code, 0) << m.out;
  auto majority = readOgsggJson(dir + "/majority.json", dir + "/majority-names.json");
  ASSERT_TRUE(majority);
  EXPECT_EQ(majority->images[0].objects.size(), 2u);
  EXPECT_EQ(majority->images[0].triplets.size(), 1u);
  EXPECT_EQ(majority->images[1].objects.size(), 1u);  // one annotator: the majority of one
}

TEST(AgreeCli, ClearErrors) {
  const std::string dir = test::scratchDir("cli-agree-errors");
  const std::string onto = test::repoPath("ontologies/teresa.owl");
  ASSERT_TRUE(writeFileAtomic(dir + "/one.json", R"([{"id": 1, "data": {"image": "a.jpg"}, "annotations": [{"completed_by": 1, "result": []}]}])"));
  const test::CliRun one = test::ogsgg("agree --ontology " + onto + " " + dir + "/one.json");
  EXPECT_NE(one.code, 0);
  EXPECT_THAT(one.out, HasSubstr("one annotator's annotation only"));
  const test::CliRun missing = test::ogsgg("agree --ontology " + onto + " " + dir + "/nope.json " + dir + "/one.json");
  EXPECT_NE(missing.code, 0);
  EXPECT_THAT(missing.out, HasSubstr("nope.json"));
  const test::CliRun ext = test::ogsgg("agree --ontology " + onto + " " + test::repoPath("sample_data/teresa-like/teresa-like.json") + " " +
                                       test::repoPath("sample_data/teresa-like/teresa-like.json") + " -o " + dir + "/report.txt");
  EXPECT_NE(ext.code, 0);
  EXPECT_THAT(ext.out, HasSubstr("report.txt"));
  // The same file twice, an output over an input, a report name for the merged dataset, annotations of other images.
  const std::string sample = test::repoPath("sample_data/teresa-like/teresa-like.json");
  const test::CliRun twice = test::ogsgg("agree --ontology " + onto + " " + sample + " " + sample);
  EXPECT_NE(twice.code, 0);
  EXPECT_THAT(twice.out, HasSubstr("is given twice"));
  ASSERT_TRUE(writeFileAtomic(dir + "/two.json", kExport));
  const test::CliRun over = test::ogsgg("agree --ontology " + onto + " " + dir + "/two.json -o " + dir + "/two.json");
  EXPECT_NE(over.code, 0);
  EXPECT_THAT(over.out, HasSubstr("is one of the annotations read"));
  const test::CliRun asReport = test::ogsgg("merge --ontology " + onto + " " + dir + "/two.json -o " + dir + "/merged.md");
  EXPECT_NE(asReport.code, 0);
  EXPECT_THAT(asReport.out, HasSubstr("merged.md"));
  const test::CliRun badConflicts = test::ogsgg("merge --ontology " + onto + " " + dir + "/two.json -o " + dir + "/m2.json --conflicts " + dir + "/c.txt");
  EXPECT_NE(badConflicts.code, 0);
  EXPECT_FALSE(std::filesystem::exists(dir + "/m2.json"));  // nothing written before every output is known good
  ASSERT_TRUE(writeFileAtomic(dir + "/other.json", R"([{"id": 1, "data": {"image": "x.jpg"}, "annotations": [{"completed_by": 1, "result": []}]},
    {"id": 2, "data": {"image": "y.jpg"}, "annotations": [{"completed_by": 2, "result": []}]}])"));
  const test::CliRun apart = test::ogsgg("agree --ontology " + onto + " " + dir + "/other.json");
  EXPECT_NE(apart.code, 0);
  EXPECT_THAT(apart.out, HasSubstr("no image is annotated by two"));
  const test::CliRun policy = test::ogsgg("merge --ontology " + onto + " a b --policy vote -o " + dir + "/m.json");
  EXPECT_NE(policy.code, 0);
  EXPECT_THAT(policy.out, HasSubstr("--policy"));
}

}  // namespace
}  // namespace ogsgg
