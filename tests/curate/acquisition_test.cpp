// Which image next (core/curate/acquisition.h): each policy's value computed by hand on a two-image pool.

#include <cmath>
#include <memory>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/curate/acquisition.h"
#include "core/util/text.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

class Acquisition : public ::testing::Test {
 protected:
  void SetUp() override {
    auto o = Ontology::load(test::repoPath("ontologies/teresa.owl"));
    ASSERT_TRUE(o);
    onto = std::make_unique<Ontology>(std::move(o).value());
    pool.classes = Vocabulary({"person", "chair"});
    pool.predicates = Vocabulary({"sitting on", "next to", "holding"});
    for (const char* id : {"A", "B"}) pool.images.push_back(SceneGraph{id, 100, 100, {{0, {0, 0, 10, 10}, {}}, {1, {20, 0, 10, 10}, {}}}, {}, {}});
    // A: the model can hardly choose between sitting on (1.5) and next to (2). B: it is sure of sitting on, but as sure of holding,
    // which C refuses (a chair is not grabbable). Row (chair, person) unscored in both.
    ScoreTable a(2, 3), b(2, 3);
    a.at(ScoreTable::rowOf(0, 1, 2), 0) = 1.5f;
    a.at(ScoreTable::rowOf(0, 1, 2), 1) = 2.f;
    b.at(ScoreTable::rowOf(0, 1, 2), 0) = 5.f;
    b.at(ScoreTable::rowOf(0, 1, 2), 1) = -5.f;
    b.at(ScoreTable::rowOf(0, 1, 2), 2) = 5.f;
    scores.predicates = pool.predicates.names();
    scores.images["A"] = a;
    scores.images["B"] = b;
    // Annotated so far: person sitting on chair, three times (names, in another vocabulary order).
    annotated.classes = Vocabulary({"chair", "person"});
    annotated.predicates = Vocabulary({"next to", "sitting on"});
    SceneGraph g{"x", 100, 100, {{1, {0, 0, 10, 10}, {}}, {0, {20, 0, 10, 10}, {}}, {0, {40, 0, 10, 10}, {}}, {0, {60, 0, 10, 10}, {}}}, {}, {}};
    g.triplets = {{0, 1, 1}, {0, 1, 2}, {0, 1, 3}};
    annotated.images = {g};
  }
  const ImageAcquisition& of(const std::vector<ImageAcquisition>& r, const std::string& id) const {
    for (const ImageAcquisition& a : r)
      if (pool.images[a.image].id == id) return a;
    throw std::runtime_error("no image " + id);
  }
  std::unique_ptr<Ontology> onto;
  Dataset pool, annotated;
  ScoreSet scores;
};

TEST_F(Acquisition, EachPolicyByHand) {
  AcquisitionOptions o;
  o.policy = AcquisitionPolicy::Combined;
  auto r = rankPool(pool, scores, annotated, *onto, o);
  ASSERT_TRUE(r) << r.error().what();
  const ImageAcquisition &a = of(*r, "A"), &b = of(*r, "B");
  // A: softmax over the two allowed, q = 1 / (1 + e^-0.5) and 1 − q: margin 2q − 1; entropy over log 2; nothing
  // refused; person next to chair never annotated.
  const double q = 1 / (1 + std::exp(-0.5));
  EXPECT_NEAR(a.uncertainty, 1 - (2 * q - 1), 1e-9);
  EXPECT_NEAR(a.entropy, -(q * std::log(q) + (1 - q) * std::log(1 - q)) / std::log(2.0), 1e-9);
  EXPECT_NEAR(a.disagreement, 0.0, 1e-12);
  EXPECT_NEAR(a.coverage, 1.0, 1e-12);
  // B: allowed 5 and −5: margin (1 − e⁻¹⁰) / (1 + e⁻¹⁰); the refused holding takes half the raw mass; person
  // sitting on chair annotated 3 times: 1 / 4.
  const double e = std::exp(-10.0);
  EXPECT_NEAR(b.uncertainty, 1 - (1 - e) / (1 + e), 1e-9);
  EXPECT_NEAR(b.disagreement, 1 - (1 + e) / (2 + e), 1e-9);
  EXPECT_NEAR(b.coverage, 0.25, 1e-12);
  // Combined: the mean of percentile ranks (A: 1, 1, 0; B: 0, 0, 1).
  EXPECT_NEAR(a.score, 2.0 / 3, 1e-12);
  EXPECT_NEAR(b.score, 1.0 / 3, 1e-12);
  EXPECT_EQ(pool.images[(*r)[0].image].id, "A");
  o.policy = AcquisitionPolicy::Disagreement;
  EXPECT_EQ(pool.images[(*rankPool(pool, scores, annotated, *onto, o))[0].image].id, "B");
  o.policy = AcquisitionPolicy::Coverage;
  EXPECT_EQ(pool.images[(*rankPool(pool, scores, annotated, *onto, o))[0].image].id, "A");
}

TEST_F(Acquisition, RandomIsASeededShuffleAndBadInputIsNamed) {
  Dataset big = pool;
  ScoreSet s = scores;
  for (int i = 0; i < 30; ++i) {
    big.images.push_back(SceneGraph{"i" + std::to_string(i), 100, 100, {{0, {0, 0, 10, 10}, {}}}, {}, {}});  // one box: scores 0
  }
  AcquisitionOptions o;
  o.policy = AcquisitionPolicy::Random;
  o.seed = 4;
  auto one = rankPool(big, s, annotated, *onto, o), again = rankPool(big, s, annotated, *onto, o);
  o.seed = 5;
  auto other = rankPool(big, s, annotated, *onto, o);
  ASSERT_TRUE(one && again && other);
  std::vector<size_t> x, y, z;
  for (size_t i = 0; i < one->size(); ++i) x.push_back((*one)[i].image), y.push_back((*again)[i].image), z.push_back((*other)[i].image);
  EXPECT_EQ(x, y);
  EXPECT_NE(x, z);
  EXPECT_EQ(std::set<size_t>(x.begin(), x.end()).size(), big.images.size());
  ScoreSet missing = scores;
  missing.images.erase("B");
  EXPECT_THAT(rankPool(pool, missing, annotated, *onto).error().what(), ::testing::HasSubstr("image B: no score table of 2 objects x 3 predicates"));
  EXPECT_THAT(parseAcquisitionPolicy("smart").error().what(), ::testing::HasSubstr("unknown policy \"smart\""));
  const std::string dir = test::scratchDir("acquisition");
  ASSERT_TRUE(writeRanking(*one, big, dir + "/order.txt", 3));
  std::string text;
  ASSERT_TRUE(readFile(dir + "/order.txt", text));
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 3);
  ASSERT_TRUE(writeRanking(*rankPool(pool, scores, annotated, *onto), pool, dir + "/order.csv"));
  ASSERT_TRUE(readFile(dir + "/order.csv", text));
  EXPECT_THAT(text, ::testing::HasSubstr("rank,image,score,uncertainty,entropy,coverage,disagreement\n1,A,0.666667,"));
  EXPECT_THAT(text, ::testing::HasSubstr(",1.000000,0.000000\n2,B,0.333333,"));
}

}  // namespace
}  // namespace ogsgg
