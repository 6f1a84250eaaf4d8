// Golden cases: tests/data/augment/<case>/{case.json, names.json, scene.json, expected.json}. Each scene
// is augmented with its case's ontology; the result must hold exactly the expected triplets, and
// every asserted triplet must be kept in its place.

#include <filesystem>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/pipeline/augmenter.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/util/text.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> cases() {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(test::repoPath("tests/data/augment")))
    if (e.is_directory()) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

class AugmentGolden : public ::testing::TestWithParam<std::string> {};

TEST_P(AugmentGolden, ClosureMatchesExpected) {
  const std::string dir = test::repoPath("tests/data/augment/" + GetParam());
  std::string text;
  ASSERT_TRUE(readFile(dir + "/case.json", text));
  const auto spec = nlohmann::json::parse(text);
  auto onto = Ontology::load(test::repoPath(spec["ontology"].get<std::string>()));
  ASSERT_TRUE(onto) << onto.error().what();
  auto scene = readOgsggJson(dir + "/scene.json", dir + "/names.json");
  ASSERT_TRUE(scene) << scene.error().what();
  auto expected = readOgsggJson(dir + "/expected.json", dir + "/names.json");
  ASSERT_TRUE(expected) << expected.error().what();
  Reasoner reasoner(*onto, SceneBinding::bind(*onto, scene->classes, scene->predicates));
  ASSERT_TRUE(reasoner.binding().problems.empty()) << reasoner.binding().problems.front();
  AugmentReport report;
  const Dataset out = augmentDataset(reasoner, *scene, {1, {}}, &report);
  ASSERT_EQ(out.images.size(), expected->images.size());
  for (size_t i = 0; i < out.images.size(); ++i) {
    const auto& got = out.images[i].triplets;
    const auto& want = expected->images[i].triplets;
    EXPECT_EQ(std::set<Triplet>(got.begin(), got.end()), std::set<Triplet>(want.begin(), want.end()));
    EXPECT_EQ(got.size(), std::set<Triplet>(got.begin(), got.end()).size()) << "duplicates";
    for (size_t k = 0; k < scene->images[i].triplets.size(); ++k) EXPECT_EQ(got[k], scene->images[i].triplets[k]);
    for (const Triplet& t : got) EXPECT_NE(t.s, t.o) << "self-loop";
  }
  EXPECT_EQ(report.added + report.asserted, [&] {
    size_t n = 0;
    for (const auto& g : out.images) n += g.triplets.size();
    return n;
  }());
}

INSTANTIATE_TEST_SUITE_P(Cases, AugmentGolden, ::testing::ValuesIn(cases()), [](const auto& info) { return info.param; });

TEST(Augment, CountsByRuleOnTeleporta) {
  OGSGG_REQUIRE_REFERENCE(path, "TeleportaOnto.owl");
  auto onto = Ontology::load(path);
  ASSERT_TRUE(onto);
  const std::string dir = test::repoPath("tests/data/augment/transitive_through_inverse");
  auto scene = readOgsggJson(dir + "/scene.json", dir + "/names.json");
  ASSERT_TRUE(scene);
  Reasoner reasoner(*onto, SceneBinding::bind(*onto, scene->classes, scene->predicates));
  AugmentReport report;
  augmentDataset(reasoner, *scene, {}, &report);
  EXPECT_EQ(report.asserted, 2u);
  EXPECT_EQ(report.added, 4u);
  // b in front of a, b behind c (inverse); c in front of a, a behind c (transitive, in derivation order).
  EXPECT_EQ(report.byRule["inverse"], 2u);
  EXPECT_EQ(report.byRule["transitive"], 2u);
  EXPECT_EQ(report.byPredicate[*scene->predicates.find("behind")], 2u);
}

}  // namespace
}  // namespace ogsgg
