// A whole evaluation: levels x k x K, report tables in every format.

#include "core/eval/evaluation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/eval/eval_fixture.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

class Evaluate : public test::TeresaEval {
 protected:
  void SetUp() override {
    TeresaEval::SetUp();
    // One image: person 0, chair 1, chair 2. GT: person sitting on chair 1. The model prefers chair 2,
    // then chair 1; and ranks "chair 1 sitting on person" (outside C) first of all.
    data.images = {image("1", {"person", "chair", "chair"}, {t(0, "sitting on", 1)}), image("2", {"person"}, {})};
    scores.images["1"] = TeresaEval::scores(3, {{1, 0, "sitting on", 0.95f}, {0, 2, "sitting on", 0.9f}, {0, 1, "sitting on", 0.8f}});
    scores.images["2"] = ScoreTable(1, 8);
  }
  ScoreSet scores;
};

TEST_F(Evaluate, LevelsChangeWhatReachesTheTop) {
  EvaluationOptions o;
  o.Ks = {1, 2};
  EvaluationReport report;
  ASSERT_TRUE(evaluate(data, scores, *onto, binding, nullptr, o, "model", report));
  ASSERT_EQ(report.rows.size(), 3u);
  EXPECT_EQ(report.ks, (std::vector<int>{1, 8}));
  EXPECT_EQ(report.imagesEvaluated, 1u);
  EXPECT_EQ(report.imagesSkipped, 1u);
  // none: chair-sitting-on-person, then chair 2; the GT is third.
  EXPECT_DOUBLE_EQ(report.rows[0].values[8][2].recall, 0.0);
  // constraints: the impossible triplet is gone; the GT is second.
  EXPECT_DOUBLE_EQ(report.rows[1].values[8][1].recall, 0.0);
  EXPECT_DOUBLE_EQ(report.rows[1].values[8][2].recall, 1.0);
  // axioms: sitting on is functional, so chair 1 is culled once chair 2 is accepted.
  EXPECT_DOUBLE_EQ(report.rows[2].values[8][2].recall, 0.0);
}

TEST_F(Evaluate, ReportsInEveryFormat) {
  EvaluationOptions o;
  EvaluationReport report;
  ASSERT_TRUE(evaluate(data, scores, *onto, binding, nullptr, o, "model", report));
  const std::string text = formatReport(report, ReportFormat::Text);
  EXPECT_THAT(text, HasSubstr("R@K (k = 1) @20"));
  EXPECT_THAT(text, HasSubstr("mR@K (k = 8 = P) @100"));
  EXPECT_THAT(text, HasSubstr("constraints"));
  const std::string md = formatReport(report, ReportFormat::Markdown);
  EXPECT_THAT(md, HasSubstr("| Variant | Post |"));
  const std::string csv = formatReport(report, ReportFormat::Csv);
  EXPECT_THAT(csv, HasSubstr("\"model\",constraints,R@K,8,20,100"));
  const auto json = nlohmann::json::parse(formatReport(report, ReportFormat::Json));
  EXPECT_EQ(json["rows"].size(), 3u);
  EXPECT_EQ(json["divisor"], "min(K, |GT|)");
  EXPECT_EQ(reportFormatFor("x.md"), ReportFormat::Markdown);
}

TEST_F(Evaluate, ZeroShotNeedsATrainingSetAndOptionsAreChecked) {
  Dataset train = data;
  train.images = {image("9", {"person", "chair"}, {t(0, "sitting on", 1)})};
  const TrainingTriplets seen = trainingTriplets(train);
  EvaluationOptions o;
  EvaluationReport report;
  ASSERT_TRUE(evaluate(data, scores, *onto, binding, &seen, o, "model", report));
  EXPECT_TRUE(report.zeroShot);
  EXPECT_EQ(report.rows[0].values[1][20].zeroShotImages, 0u);  // its only GT triplet was seen in training
  EXPECT_THAT(formatReport(report, ReportFormat::Text), HasSubstr("zR@K"));
  EvaluationOptions bad;
  bad.Ks = {0};
  auto s = evaluate(data, scores, *onto, binding, nullptr, bad, "x", report);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().message, "Ks: K must be at least 1, got 0");
}

}  // namespace
}  // namespace ogsgg
