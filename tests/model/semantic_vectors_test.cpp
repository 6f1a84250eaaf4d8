// Word vectors: the three file variants load identically; lookup rules; the shipped WordNet vectors.

#include "core/model/semantic_vectors.h"

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

double cosine(const std::vector<float>& a, const std::vector<float>& b) {
  double ab = 0, aa = 0, bb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    ab += static_cast<double>(a[i]) * b[i];
    aa += static_cast<double>(a[i]) * a[i];
    bb += static_cast<double>(b[i]) * b[i];
  }
  return ab / std::sqrt(aa * bb);
}

SemanticVectors small() {
  SemanticVectors v(3);
  v.add("walking", {1, 0, 0});
  v.add("frame", {0, 1, 0});
  v.add("chair", {0.5f, 0.25f, -2});
  v.add("dining_table", {3, 4, 0});
  return v;
}

TEST(SemanticVectors, TextWithAndWithoutHeaderAndBinaryLoadTheSame) {
  const std::string dir = test::scratchDir("vectors");
  ASSERT_TRUE(small().write(dir + "/with-header.vec"));
  ASSERT_TRUE(small().write(dir + "/binary.bin", true));
  std::ofstream(dir + "/glove.txt") << "walking 1 0 0\nframe 0 1 0\nchair 0.5 0.25 -2\ndining_table 3 4 0\n";
  for (const char* name : {"/with-header.vec", "/binary.bin", "/glove.txt"}) {
    auto v = SemanticVectors::load(dir + name);
    ASSERT_TRUE(v) << name << ": " << v.error().what();
    EXPECT_EQ(v->dim(), 3) << name;
    EXPECT_EQ(v->size(), 4u) << name;
    ASSERT_NE(v->find("chair"), nullptr);
    EXPECT_FLOAT_EQ(v->find("chair")[2], -2.0f) << name;
    EXPECT_FLOAT_EQ(v->find("dining_table")[1], 4.0f) << name;
  }
}

TEST(SemanticVectors, PhrasesAreAveragedAndNormalised) {
  const SemanticVectors v = small();
  auto frame = v.lookup("WalkingFrame");
  ASSERT_TRUE(frame.found());
  EXPECT_EQ(frame.vector, (std::vector<float>{0.5f, 0.5f, 0}));
  EXPECT_EQ(v.lookup("walking_frame").vector, frame.vector);
  auto unit = v.lookup("walking frame", true);
  EXPECT_NEAR(unit.vector[0], std::sqrt(0.5), 1e-6);
  // A whole-name token wins over its words.
  EXPECT_EQ(v.lookup("dining table").vector, (std::vector<float>{3, 4, 0}));
  EXPECT_NEAR(v.lookup("DiningTable", true).vector[1], 0.8, 1e-6);
}

TEST(SemanticVectors, MissingNamesAreReportedByName) {
  const SemanticVectors v = small();
  auto partial = v.lookup("walking stick");
  EXPECT_FALSE(partial.found());
  EXPECT_EQ(partial.missing, std::vector<std::string>{"stick"});
  EXPECT_EQ(v.missing({"chair", "sofa", "walking frame", "coffee cup"}), (std::vector<std::string>{"sofa", "coffee cup"}));
}

TEST(SemanticVectors, SubsetHasWhatTheVocabularyNeeds) {
  const std::string dir = test::scratchDir("vectors-subset");
  ASSERT_TRUE(small().writeSubset({"walking frame", "chair"}, dir + "/subset.vec"));
  auto v = SemanticVectors::load(dir + "/subset.vec");
  ASSERT_TRUE(v);
  EXPECT_EQ(v->size(), 3u);
  EXPECT_EQ(v->find("dining_table"), nullptr);
}

TEST(SemanticVectors, BadFilesAreNamed) {
  const std::string dir = test::scratchDir("vectors-bad");
  std::ofstream(dir + "/bad.vec") << "2 3\nchair 1 2 3\ntable 1 two 3\n";
  auto v = SemanticVectors::load(dir + "/bad.vec");
  ASSERT_FALSE(v);
  EXPECT_THAT(v.error().what(), HasSubstr("bad.vec:3: \"two\" is not a number"));
  std::ofstream(dir + "/short.vec") << "3 3\nchair 1 2 3\n";
  EXPECT_THAT(SemanticVectors::load(dir + "/short.vec").error().message, HasSubstr("announces 3 vectors, the file holds 1"));
}

class ShippedVectors : public ::testing::Test {
 protected:
  void SetUp() override {
    auto v = SemanticVectors::load(test::repoPath("resources/vectors/wordnet-250.vec"));
    ASSERT_TRUE(v) << v.error().what();
    vectors = std::make_unique<SemanticVectors>(std::move(v).value());
  }
  std::unique_ptr<SemanticVectors> vectors;
};

TEST_F(ShippedVectors, SimilarThingsAreCloser) {
  EXPECT_EQ(vectors->dim(), 250);
  const std::vector<std::array<const char*, 3>> triples = {
      {"chair", "sofa", "apple"},   {"cup", "mug", "window"},     {"person", "woman", "table"},   {"pen", "pencil", "window"},
      {"table", "desk", "dog"},     {"car", "truck", "cup"},      {"dog", "cat", "chair"},        {"apple", "orange", "table"},
      {"bus", "train", "plant"},    {"shirt", "jacket", "door"},  {"bottle", "glass", "tree"},    {"plate", "bowl", "horse"},
      {"bed", "pillow", "street"},  {"laptop", "phone", "banana"}, {"horse", "zebra", "book"},    {"tree", "plant", "car"},
      {"window", "door", "pizza"},  {"shoe", "boot", "cup"},      {"boy", "girl", "chair"},       {"man", "woman", "lamp"},
      {"bench", "chair", "bird"},   {"cabinet", "shelf", "dog"},  {"counter", "table", "bird"},   {"food", "pizza", "lamp"},
      {"paper", "book", "horse"}};
  int holds = 0;
  for (const auto& [a, b, c] : triples) {
    const auto va = vectors->lookup(a), vb = vectors->lookup(b), vc = vectors->lookup(c);
    ASSERT_TRUE(va.found() && vb.found() && vc.found()) << a << " " << b << " " << c;
    const double ab = cosine(va.vector, vb.vector), ac = cosine(va.vector, vc.vector);
    if (ab > ac) ++holds;
    else std::printf("  fails: cos(%s, %s) = %.3f <= cos(%s, %s) = %.3f\n", a, b, ab, a, c, ac);
  }
  std::printf("  %d of %zu triples hold\n", holds, triples.size());
  EXPECT_GE(holds, static_cast<int>(std::ceil(0.85 * static_cast<double>(triples.size()))));
}

TEST_F(ShippedVectors, CoverTheProjectsNames) {
  std::ifstream words(test::repoPath("resources/vectors/words.txt"));
  std::string line;
  std::vector<std::string> names;
  while (std::getline(words, line)) {
    if (line.empty() || line[0] == '#') continue;
    names.push_back(line.substr(0, line.find(" =")));
  }
  EXPECT_GT(names.size(), 200u);
  EXPECT_EQ(vectors->missing(names), std::vector<std::string>{});
}

}  // namespace
}  // namespace ogsgg
