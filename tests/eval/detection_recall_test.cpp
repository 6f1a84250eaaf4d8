// SGDet: triplets ranked on a detector's boxes, matched to the annotation by predicate, classes and IoU ≥ 0.5.

#include "core/eval/detection_recall.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/eval/eval_fixture.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

TEST(DetectionRecall, IntersectionOverUnion) {
  EXPECT_DOUBLE_EQ(intersectionOverUnion({0, 0, 10, 10}, {0, 0, 10, 10}), 1.0);
  EXPECT_DOUBLE_EQ(intersectionOverUnion({0, 0, 10, 10}, {5, 0, 10, 10}), 50.0 / 150);
  EXPECT_DOUBLE_EQ(intersectionOverUnion({0, 0, 10, 10}, {10, 0, 10, 10}), 0.0);
  EXPECT_DOUBLE_EQ(intersectionOverUnion({0, 0, 10, 10}, {2, 2, 4, 4}), 16.0 / 100);
}

class DetectionRecallTest : public test::TeresaEval {
 protected:
  // Image 1: a person sitting on a chair and holding a cup; image 2: a person next to a chair.
  void SetUp() override {
    TeresaEval::SetUp();
    SceneGraph one = image("1", {"person", "chair", "cup"}, {t(0, "sitting on", 1), t(0, "holding", 2)});
    one.objects[0].box = {0, 0, 100, 200};
    one.objects[1].box = {50, 150, 100, 100};
    one.objects[2].box = {300, 300, 20, 20};
    SceneGraph two = image("2", {"person", "chair"}, {t(0, "next to", 1)});
    gt.classes = data.classes;
    gt.predicates = data.predicates;
    gt.images = {one, two};
  }
  // The detector found image 1's three objects, the cup `cupShift` pixels to the right; image 2 not at all.
  Dataset detected(double cupShift, const std::string& cupClass = "cup") const {
    Dataset d;
    d.classes = Vocabulary({"chair", "person", cupClass});  // another order than the test set's: matched by name
    d.predicates = data.predicates;
    SceneGraph g;
    g.id = "1";
    g.objects = {{1, {5, 5, 100, 200}, 0.9f}, {0, {55, 150, 100, 100}, 0.8f}, {2, {300 + cupShift, 300, 20, 20}, 0.7f}};
    d.images = {g};
    return d;
  }
  ScoreSet scoresOn() const {
    ScoreSet s;
    s.images["1"] = scores(3, {{0, 1, "sitting on", 0.9f}, {0, 2, "holding", 0.8f}});
    return s;
  }
  Dataset gt;
};

TEST_F(DetectionRecallTest, BoxesMustOverlapAndClassesAgree) {
  DetectionRecallOptions o;
  o.levels = {PostLevel::None};
  o.Ks = {1, 20};
  // The cup 10 px off: IoU 1/3, not a match. Image 2 has no detections: recall 0.
  auto r = evaluateDetections(gt, detected(10), scoresOn(), *onto, o);
  ASSERT_TRUE(r) << r.error().what();
  EXPECT_EQ(r->images, 2u);
  EXPECT_EQ(r->withoutDetections, 1u);
  ASSERT_EQ(r->rows.size(), 1u);
  EXPECT_DOUBLE_EQ(r->rows[0].recall.at(20), (0.5 + 0) / 2);
  EXPECT_DOUBLE_EQ(r->rows[0].meanRecall.at(20), 1.0 / 8);  // sitting on 1, holding 0, next to 0; over P = 8
  // The cup 2 px off: IoU 0.82; both of image 1's triplets match within 20, one within 1.
  r = evaluateDetections(gt, detected(2), scoresOn(), *onto, o);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->rows[0].recall.at(1), 0.5 / 2);
  EXPECT_DOUBLE_EQ(r->rows[0].recall.at(20), 1.0 / 2);
  EXPECT_DOUBLE_EQ(r->rows[0].meanRecall.at(20), 2.0 / 8);
  // A detected class the test set does not have never matches.
  r = evaluateDetections(gt, detected(2, "mug"), scoresOn(), *onto, o);
  ASSERT_TRUE(r);
  EXPECT_DOUBLE_EQ(r->rows[0].recall.at(20), 0.5 / 2);
  const std::string md = formatDetectionRecall(*r, ReportFormat::Markdown);
  EXPECT_THAT(md, HasSubstr("| level | R@1  | R@20 | mR@1 | mR@20 |"));
  EXPECT_THAT(md, HasSubstr("| none  | 25.0 | 25.0 | 12.5 | 12.5  |"));
}

TEST_F(DetectionRecallTest, OntologyPruningRunsOnTheDetectedClasses) {
  // The model is sure the chair sits on the person: only the baseline keeps that in the top 1.
  ScoreSet s = scoresOn();
  s.images["1"].at(ScoreTable::rowOf(1, 0, 3), pred("sitting on")) = 0.99f;
  DetectionRecallOptions o;
  o.levels = {PostLevel::None, PostLevel::Constraints};
  o.Ks = {1};
  o.k = 1;
  auto r = evaluateDetections(gt, detected(2), s, *onto, o);
  ASSERT_TRUE(r) << r.error().what();
  EXPECT_DOUBLE_EQ(r->rows[0].recall.at(1), 0.0);
  EXPECT_DOUBLE_EQ(r->rows[1].recall.at(1), 0.5 / 2);
}

TEST_F(DetectionRecallTest, AScoreTableOfTheWrongShapeNamesTheImage) {
  ScoreSet s;
  s.images["1"] = scores(2, {});
  auto r = evaluateDetections(gt, detected(2), s, *onto, {});
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error().what(), HasSubstr("image 1: no score table of 3 detected objects x 8 predicates"));
}

TEST(KeepMostConfident, KeepsTheMostConfidentInTheirOrderAndRenumbersTriplets) {
  Dataset d;
  SceneGraph g;
  g.id = "a";
  // Scores 0.1, 0.9, none (certain), 0.5, 0.9: the three kept are 1, 2 and 4 (the tie at 0.9 keeps the file's order).
  g.objects = {{0, {0, 0, 1, 1}, 0.1f}, {1, {1, 0, 1, 1}, 0.9f}, {2, {2, 0, 1, 1}, std::nullopt}, {3, {3, 0, 1, 1}, 0.5f}, {4, {4, 0, 1, 1}, 0.9f}};
  g.triplets = {{1, 0, 4}, {0, 0, 1}, {2, 1, 1}};
  SceneGraph small;
  small.id = "b";
  small.objects = {{0, {0, 0, 1, 1}, 0.2f}};
  d.images = {g, small};
  EXPECT_EQ(keepMostConfident(d, 3), 1u);
  ASSERT_EQ(d.images[0].objects.size(), 3u);
  EXPECT_EQ(d.images[0].objects[0].cls, 1);
  EXPECT_EQ(d.images[0].objects[1].cls, 2);
  EXPECT_EQ(d.images[0].objects[2].cls, 4);
  EXPECT_EQ(d.images[0].triplets, (std::vector<Triplet>{{0, 0, 2}, {1, 1, 0}}));
  EXPECT_EQ(d.images[1].objects.size(), 1u);
  EXPECT_EQ(keepMostConfident(d, 3), 0u);  // nothing left to cut
}

TEST_F(DetectionRecallTest, TheReportSaysWhenDetectionsWereCut) {
  DetectionRecallOptions o;
  o.levels = {PostLevel::None};
  auto r = evaluateDetections(gt, detected(0), scoresOn(), *onto, o);
  ASSERT_TRUE(r) << r.error().what();
  EXPECT_THAT(formatDetectionRecall(*r, ReportFormat::Text), ::testing::Not(HasSubstr("most confident")));
  r->maxDetections = 80;
  r->trimmed = 1;
  EXPECT_THAT(formatDetectionRecall(*r, ReportFormat::Text), HasSubstr("at most 80 detections per image, the most confident (1 image had more)"));
}

}  // namespace
}  // namespace ogsgg
