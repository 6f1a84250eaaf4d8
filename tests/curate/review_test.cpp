// The review queue on hand-made cases: each kind of finding, its score as docs/curation.md defines it, its fix, the
// image's pooled score, determinism; its scoring against a manifest; dismissed findings kept and read back.

#include <cmath>
#include <memory>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/curate/dismissed_findings.h"
#include "core/curate/review.h"
#include "core/curate/review_report.h"
#include "core/curate/review_scoring.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

double logistic(double x) { return 1 / (1 + std::exp(-x)); }

class Review : public ::testing::Test {
 protected:
  void SetUp() override {
    auto o = Ontology::load(test::repoPath("ontologies/teresa.owl"));
    ASSERT_TRUE(o);
    onto = std::make_unique<Ontology>(std::move(o).value());
    ds.classes = Vocabulary({"person", "chair", "table", "cup"});
    ds.predicates = Vocabulary({"on top of", "below", "behind", "in front of", "next to", "holding", "sitting at", "sitting on"});
    // Image a: person 1, chair 1, chair 2, table 1, cup 1, and cup 2 on cup 1's box.
    SceneGraph a{"a", 640, 480, {}, {}, {}};
    for (auto [c, x] : std::vector<std::pair<std::string, double>>{{"person", 10}, {"chair", 100}, {"chair", 200}, {"table", 300}, {"cup", 400}, {"cup", 400}})
      a.objects.push_back({*ds.classes.find(c), {x, 50, 60, 80}, std::nullopt});
    a.triplets = {{0, p("next to"), 1}, {4, p("behind"), 3}, {0, p("sitting at"), 3}};
    // Image b: person 1 sitting on two chairs (a violation: sitting on is functional).
    SceneGraph b{"b", 640, 480, {}, {}, {}};
    for (auto [c, x] : std::vector<std::pair<std::string, double>>{{"person", 10}, {"chair", 100}, {"chair", 200}})
      b.objects.push_back({*ds.classes.find(c), {x, 50, 60, 80}, std::nullopt});
    b.triplets = {{0, p("sitting on"), 1}, {0, p("sitting on"), 2}};
    ds.images = {a, b};
    // The model: reads "person next to chair 1" as sitting on, the cup the other way round (table behind cup), and
    // sees the person next to chair 2, which nobody wrote. Image b: no scores (NaN).
    ScoreTable t(6, 8);
    t.at(ScoreTable::rowOf(0, 1, 6), p("next to")) = 0.1f;
    t.at(ScoreTable::rowOf(0, 1, 6), p("sitting on")) = 2.0f;
    t.at(ScoreTable::rowOf(4, 3, 6), p("behind")) = 0.3f;
    t.at(ScoreTable::rowOf(3, 4, 6), p("behind")) = 1.8f;
    t.at(ScoreTable::rowOf(0, 3, 6), p("sitting at")) = 3.0f;
    t.at(ScoreTable::rowOf(0, 2, 6), p("next to")) = 2.5f;
    scores.predicates = ds.predicates.names();
    scores.images["a"] = t;
    scores.images["b"] = ScoreTable(3, 8);
    proposals.classes = Vocabulary({"table", "chair"});
    proposals.images = {SceneGraph{"a", 640, 480, {{0, {200, 50, 60, 80}, 0.9f}, {1, {100, 52, 60, 80}, 0.95f}}, {}, {}}};
  }
  int p(const std::string& name) const { return *ds.predicates.find(name); }
  const Finding* find(const ReviewReport& r, FindingKind kind) const {
    for (const Finding& f : r.findings)
      if (f.kind == kind) return &f;
    return nullptr;
  }

  std::unique_ptr<Ontology> onto;
  Dataset ds, proposals;
  ScoreSet scores;
};

TEST_F(Review, EachKindWithItsScoreEvidenceAndFix) {
  auto r = reviewDataset(ds, *onto, &scores, &proposals);
  ASSERT_TRUE(r) << r.error().what();
  const Finding* wrong = find(*r, FindingKind::WrongPredicate);
  ASSERT_TRUE(wrong);
  EXPECT_EQ(*wrong->triplet, (Triplet{0, p("next to"), 1}));
  EXPECT_NEAR(wrong->score, logistic(2.0 - 0.1), 1e-6);  // × (1 − 0): no annotated triplet scores below 0.1
  EXPECT_EQ(wrong->fix.kind, FindingFix::Kind::SetPredicate);
  EXPECT_EQ(wrong->fix.triplet, (Triplet{0, p("sitting on"), 1}));
  EXPECT_THAT(wrong->evidence, HasSubstr("ranks sitting on (2.00) above the annotated next to (0.10)"));

  const Finding* reversed = find(*r, FindingKind::Reversed);
  ASSERT_TRUE(reversed);
  EXPECT_EQ(*reversed->triplet, (Triplet{4, p("behind"), 3}));
  EXPECT_NEAR(reversed->score, logistic(1.8 - 0.3) * (2.0 / 3.0), 1e-6);  // 1 of the 3 annotated triplets scores below 0.3
  EXPECT_EQ(reversed->fix.triplet, (Triplet{3, p("behind"), 4}));
  EXPECT_THAT(reversed->evidence, HasSubstr("prefers table 1 behind cup 1"));

  // Missing: person 1 next to chair 2 scores 2.5, above 2 of the 3 annotated triplets (0.1, 0.3, 3.0). The two
  // suggested fixes above are not proposed again as missing.
  const Finding* missing = find(*r, FindingKind::Missing);
  ASSERT_TRUE(missing);
  EXPECT_EQ(*missing->triplet, (Triplet{0, p("next to"), 2}));
  EXPECT_NEAR(missing->score, 2.0 / 3.0, 1e-12);
  EXPECT_EQ(missing->fix.kind, FindingFix::Kind::AddTriplet);
  size_t missingCount = 0;
  for (const Finding& f : r->findings) missingCount += f.kind == FindingKind::Missing;
  EXPECT_EQ(missingCount, 1u);

  const Finding* violation = find(*r, FindingKind::Violation);
  ASSERT_TRUE(violation);
  EXPECT_EQ(ds.images[violation->image].id, "b");
  EXPECT_EQ(violation->score, 1.0);
  EXPECT_THAT(violation->evidence, HasSubstr("sitting on is functional"));

  const Finding* duplicate = find(*r, FindingKind::DuplicateBox);
  ASSERT_TRUE(duplicate);
  EXPECT_EQ(duplicate->objects, (std::vector<int>{4, 5}));
  EXPECT_EQ(duplicate->fix.kind, FindingFix::Kind::DeleteObject);
  EXPECT_EQ(duplicate->fix.object, 5);  // the one without triplets
  EXPECT_DOUBLE_EQ(duplicate->score, 1.0);

  // The detector sees a table in chair 2 (0.9, IoU 1); it agrees on chair 1 (IoU 0.95).
  const Finding* boxClass = find(*r, FindingKind::BoxClass);
  ASSERT_TRUE(boxClass);
  EXPECT_EQ(boxClass->objects, std::vector<int>{2});
  EXPECT_NEAR(boxClass->score, 0.9, 1e-6);
  EXPECT_EQ(boxClass->fix.className, "table");
  size_t boxClasses = 0;
  for (const Finding& f : r->findings) boxClasses += f.kind == FindingKind::BoxClass;
  EXPECT_EQ(boxClasses, 1u);

  // Best first; each image's score pools its findings as 1 − Π(1 − s).
  for (size_t i = 1; i < r->findings.size(); ++i) EXPECT_GE(r->findings[i - 1].score, r->findings[i].score);
  for (const ImageReview& img : r->images) {
    double keep = 1;
    size_t n = 0;
    for (const Finding& f : r->findings)
      if (f.image == img.image) keep *= 1 - f.score, ++n;
    EXPECT_NEAR(img.score, 1 - keep, 1e-12);
    EXPECT_EQ(img.findings, n);
  }
  // Without a model: no model-based kinds.
  auto bare = reviewDataset(ds, *onto, nullptr, nullptr);
  ASSERT_TRUE(bare);
  for (const Finding& f : bare->findings) EXPECT_TRUE(f.kind == FindingKind::Violation || f.kind == FindingKind::DuplicateBox) << findingKindName(f.kind);
}

TEST_F(Review, TheSameQueueOnAnyNumberOfThreadsAndItsFiles) {
  ReviewOptions one, two;
  one.run.threads = 1;
  two.run.threads = 2;
  auto a = reviewDataset(ds, *onto, &scores, &proposals, one), b = reviewDataset(ds, *onto, &scores, &proposals, two);
  ASSERT_TRUE(a && b);
  EXPECT_EQ(reviewJson(*a, ds), reviewJson(*b, ds));
  // The JSON file is one document (written a line per image and per finding): every finding in it, in order.
  const nlohmann::json doc = nlohmann::json::parse(reviewJson(*a, ds));
  ASSERT_EQ(doc["findings"].size(), a->findings.size());
  ASSERT_EQ(doc["images"].size(), a->images.size());
  size_t counted = 0;
  for (const auto& [kind, n] : doc["counts"].items()) counted += n.get<size_t>();
  EXPECT_EQ(counted, a->findings.size());
  bool fixText = false;
  for (size_t i = 0; i < a->findings.size(); ++i) {
    EXPECT_EQ(doc["findings"][i]["kind"], findingKindName(a->findings[i].kind));
    EXPECT_DOUBLE_EQ(doc["findings"][i]["score"].get<double>(), a->findings[i].score);
    fixText = fixText || doc["findings"][i]["fix"].value("text", "") == "make it person 1 sitting on chair 1";
  }
  EXPECT_TRUE(fixText);
  ReviewReport empty;
  const nlohmann::json none = nlohmann::json::parse(reviewJson(empty, ds));
  EXPECT_TRUE(none["findings"].empty() && none["images"].empty());
  EXPECT_THAT(reviewCsv(*a, ds), HasSubstr("wrong-predicate,a,0.870,0 1,person 1 next to chair 1,"));
  EXPECT_THAT(reviewMarkdown(*a, ds), HasSubstr("| wrong-predicate | 1 |"));
  // A score table of the wrong shape is named.
  ScoreSet bad = scores;
  bad.images["a"] = ScoreTable(5, 8);
  EXPECT_THAT(reviewDataset(ds, *onto, &bad, nullptr).error().what(), HasSubstr("image a: no score table of 6 objects x 8 predicates"));
}

TEST(ReviewExpected, AnUnmetExistentialIsFoundWithTheModelsBestCandidate) {
  auto o = Ontology::load(test::repoPath("tests/data/ontology/kitchen-restrictions.ttl"));
  ASSERT_TRUE(o) << o.error().what();
  Dataset ds;
  ds.classes = Vocabulary({"drawer", "handle", "knob"});
  ds.predicates = Vocabulary({"has part", "part of"});
  ds.images = {SceneGraph{"1", 100, 100, {{0, {0, 0, 50, 50}, {}}, {1, {10, 10, 5, 5}, {}}, {2, {30, 30, 5, 5}, {}}}, {}, {}},
               SceneGraph{"2", 100, 100, {{0, {0, 0, 50, 50}, {}}, {1, {10, 10, 5, 5}, {}}}, {{1, 1, 0}}, {}}};  // handle part of drawer
  auto r = reviewDataset(ds, *o, nullptr, nullptr);
  ASSERT_TRUE(r) << r.error().what();
  ASSERT_EQ(r->findings.size(), 1u);  // image 2's drawer has its handle (stated the other way round)
  const Finding& f = r->findings[0];
  EXPECT_EQ(f.kind, FindingKind::ExpectedMissing);
  EXPECT_EQ(ds.images[f.image].id, "1");
  EXPECT_THAT(f.evidence, HasSubstr("drawer 1 has no ∃ has part.handle"));
  EXPECT_DOUBLE_EQ(f.score, 0.5);
  // With a model, the best candidate is proposed: the handle (allowed) over the knob (∀ has part.handle refuses it).
  ScoreSet s;
  s.predicates = ds.predicates.names();
  ScoreTable t(3, 2);
  t.at(ScoreTable::rowOf(0, 2, 3), 0) = 5.f;  // drawer has part knob: refused by C
  t.at(ScoreTable::rowOf(1, 0, 3), 1) = 1.f;  // handle part of drawer
  s.images["1"] = t;
  ScoreTable t2(2, 2, 0.f);
  s.images["2"] = t2;
  auto withModel = reviewDataset(ds, *o, &s, nullptr);
  ASSERT_TRUE(withModel);
  const Finding* e = nullptr;
  for (const Finding& x : withModel->findings)
    if (x.kind == FindingKind::ExpectedMissing) e = &x;
  ASSERT_TRUE(e);
  EXPECT_EQ(e->fix.kind, FindingFix::Kind::AddTriplet);
  EXPECT_EQ(e->fix.triplet, (Triplet{1, 1, 0}));
}

TEST(ReviewScoring, AveragePrecisionAndRecallAgainstTheManifest) {
  auto o = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  ASSERT_TRUE(o);
  Dataset ds;
  ds.classes = Vocabulary({"person", "chair", "table"});
  ds.predicates = Vocabulary({"next to", "sitting on", "behind", "in front of"});
  ds.images = {SceneGraph{"x", 100, 100, {{0, {0, 0, 9, 9}, {}}, {1, {20, 0, 9, 9}, {}}, {2, {40, 0, 9, 9}, {}}, {1, {60, 0, 9, 9}, {}}}, {}, {}}};
  NoiseManifest m;
  using K = InjectedError::Kind;
  m.errors = {{K::WrongPredicate, "x", {0, 0, 1}, {0, 1, 1}, -1, -1},
              {K::WrongPredicate, "x", {0, 0, 2}, {0, 2, 2}, -1, -1},
              {K::WrongPredicate, "x", {0, 0, 3}, {0, 1, 3}, -1, -1},
              {K::Missing, "x", {-1, -1, -1}, {1, 2, 2}, -1, -1},
              {K::Missing, "x", {-1, -1, -1}, {3, 0, 2}, -1, -1}};
  ReviewReport r;
  auto finding = [](FindingKind k, double score, Triplet t) { return Finding{k, 0, {t.s, t.o}, t, score, "", {}}; };
  // Wrong-predicate, ranked: hit, miss, hit (and the third error never found): AP = (1/1 + 2/3) / 3.
  r.findings = {finding(FindingKind::WrongPredicate, 0.9, {0, 0, 1}), finding(FindingKind::WrongPredicate, 0.8, {2, 0, 1}),
                finding(FindingKind::WrongPredicate, 0.7, {0, 0, 2}),
                // Missing: 2 lost, cut-off 4; the second dropped triplet proposed the other way round (table next to chair 2).
                finding(FindingKind::Missing, 0.9, {0, 0, 2}), finding(FindingKind::Missing, 0.8, {2, 0, 3}),
                finding(FindingKind::Missing, 0.7, {1, 0, 2}), finding(FindingKind::Missing, 0.6, {0, 1, 2}),
                finding(FindingKind::Missing, 0.5, {1, 2, 2})};
  const ManifestScore s = scoreAgainstManifest(r, m, ds, *o);
  ASSERT_EQ(s.kinds.size(), 5u);
  EXPECT_EQ(s.kinds[0].kind, "wrong-predicate");
  EXPECT_EQ(s.kinds[0].errors, 3u);
  EXPECT_EQ(s.kinds[0].matched, 2u);
  EXPECT_NEAR(s.kinds[0].averagePrecision, (1.0 + 2.0 / 3.0) / 3.0, 1e-12);
  EXPECT_EQ(s.kinds[3].kind, "missing");
  EXPECT_EQ(s.missingLost, 2u);
  EXPECT_EQ(s.kinds[3].cutoff, 4u);
  EXPECT_DOUBLE_EQ(s.kinds[3].recallAtCutoff, 0.5);  // within the first 4: only the restated one (place 2); (1 behind 2) is 5th
  EXPECT_NEAR(s.kinds[3].averagePrecision, (1.0 / 2 + 2.0 / 5) / 2, 1e-12);
  EXPECT_THAT(manifestScoreMarkdown(s), HasSubstr("| wrong-predicate | 3 | 3 | 2 | 0.556 |"));
}

TEST_F(Review, DismissedFindingsStayDismissedOnAnotherRun) {
  auto first = reviewDataset(ds, *onto, &scores, &proposals);
  ASSERT_TRUE(first);
  const Finding* wrong = find(*first, FindingKind::WrongPredicate);
  const Finding* violation = find(*first, FindingKind::Violation);
  ASSERT_TRUE(wrong && violation);
  DismissedFindings d;
  d.insert(*wrong, ds);
  d.insert(*violation, ds);
  const std::string path = test::scratchDir("dismissed") + "/a.json.dismissed.json";
  ASSERT_TRUE(d.write(path));
  auto back = DismissedFindings::read(path);
  ASSERT_TRUE(back) << back.error().what();
  EXPECT_EQ(back->json(), d.json());
  // Another model (other scores, so other evidence and scores): the same two errors are still known as dismissed.
  ScoreSet other = scores;
  for (auto& [id, t] : other.images)
    for (int r = 0; r < t.rows(); ++r)
      for (int q = 0; q < t.predicates(); ++q) t.at(r, q) = 1.5f * t.at(r, q) + 0.2f;
  auto second = reviewDataset(ds, *onto, &other, &proposals);
  ASSERT_TRUE(second);
  size_t dropped = 0;
  const ReviewReport left = back->without(*second, ds, &dropped);
  EXPECT_EQ(dropped, 2u);
  EXPECT_EQ(left.findings.size(), second->findings.size() - 2);
  for (const Finding& f : left.findings) EXPECT_FALSE(back->contains(f, ds)) << f.evidence;
  // The image scores are pooled again from what is left: image b's only finding was the violation.
  for (const ImageReview& i : left.images) {
    double keep = 1;
    size_t n = 0;
    for (const Finding& f : left.findings)
      if (f.image == i.image) keep *= 1 - f.score, ++n;
    EXPECT_NEAR(i.score, 1 - keep, 1e-12);
    EXPECT_EQ(i.findings, n);
  }
}

TEST_F(Review, AViolationDismissedWithoutItsAxiomIsEveryViolationOfTheTriplet) {
  auto r = reviewDataset(ds, *onto, &scores, &proposals);
  ASSERT_TRUE(r);
  const Finding* violation = find(*r, FindingKind::Violation);
  ASSERT_TRUE(violation && violation->triplet);
  const SceneGraph& g = ds.images[violation->image];
  nlohmann::json entry{{"image", g.id}, {"kind", "violation"}, {"objects", violation->objects},
                       {"triplet", {violation->triplet->s, ds.predicates.name(violation->triplet->p), violation->triplet->o}}};
  auto d = DismissedFindings::parse(nlohmann::json{{"format", "ogsgg-dismissed-findings"}, {"version", 1}, {"dismissed", {entry}}}.dump(), "d.json");
  ASSERT_TRUE(d) << d.error().what();
  EXPECT_TRUE(d->contains(*violation, ds));
  entry["axiom"] = "another axiom";  // with an axiom, only that one
  auto other = DismissedFindings::parse(nlohmann::json{{"format", "ogsgg-dismissed-findings"}, {"version", 1}, {"dismissed", {entry}}}.dump(), "d.json");
  ASSERT_TRUE(other);
  EXPECT_FALSE(other->contains(*violation, ds));
}

TEST(DismissedFindingsFile, WhatIsWrongIsNamed) {
  const std::pair<const char*, const char*> cases[] = {
      {"not json", "d.json"},
      {"[1]", "is not a JSON object"},
      {R"({"format": "other", "version": 1, "dismissed": []})", "format"},
      {R"({"format": "ogsgg-dismissed-findings", "version": 9, "dismissed": []})", "newer than this program reads"},
      {R"({"format": "ogsgg-dismissed-findings", "version": 1})", "dismissed"},
      {R"({"format": "ogsgg-dismissed-findings", "version": 1, "dismissed": [{"kind": "reversed"}]})", "dismissed[0].image"},
      {R"({"format": "ogsgg-dismissed-findings", "version": 1, "dismissed": [{"image": "1", "kind": "reversed", "objects": [-1]}]})", "dismissed[0].objects"},
      {R"({"format": "ogsgg-dismissed-findings", "version": 1, "dismissed": [{"image": "1", "kind": "reversed", "triplet": [0, 1, 2]}]})", "dismissed[0].triplet"},
      {R"({"format": "ogsgg-dismissed-findings", "version": 1, "dismissed": [{"image": "1", "kind": "missing"}, 3]})", "dismissed[1]"},
  };
  for (const auto& [text, said] : cases) {
    auto d = DismissedFindings::parse(text, "d.json");
    ASSERT_FALSE(d) << text;
    EXPECT_THAT(d.error().what(), HasSubstr("d.json")) << text;
    EXPECT_THAT(d.error().what(), HasSubstr(said)) << text;
  }
  auto empty = DismissedFindings::parse(R"({"format": "ogsgg-dismissed-findings", "version": 1, "dismissed": []})", "d.json");
  ASSERT_TRUE(empty);
  EXPECT_TRUE(empty->empty());
  EXPECT_FALSE(DismissedFindings::read("/dev/zero"));
}

}  // namespace
}  // namespace ogsgg
