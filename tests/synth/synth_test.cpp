// The synthetic world: deterministic, ontology-clean robot scenes, and the shape of the paper's datasets.

#include "core/synth/scene_generator.h"

#include <cstdio>
#include <set>

#include <gtest/gtest.h>

#include "core/ontology/dataset_reasoning.h"
#include "core/pipeline/dataset_stats.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/synth/renderer.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using synth::Profile;

TEST(Synth, SameSeedSameBytes) {
  for (Profile p : {Profile::TeresaLike, Profile::VgLike}) {
    const synth::SceneGenerator a(p, 7), b(p, 7), c(p, 8);
    EXPECT_EQ(writeOgsggJsonImages(a.dataset(30)), writeOgsggJsonImages(b.dataset(30)));
    EXPECT_NE(writeOgsggJsonImages(a.dataset(30)), writeOgsggJsonImages(c.dataset(30)));
    const auto pa = synth::renderPng(a.scene(3), p), pb = synth::renderPng(b.scene(3), p);
    ASSERT_TRUE(pa && pb);
    EXPECT_EQ(*pa, *pb);
    // Image i does not depend on how many images are made, nor on the thread count.
    EXPECT_EQ(writeOgsggJsonImages(a.dataset(5, {1, {}})).substr(0, 200), writeOgsggJsonImages(a.dataset(30, {2, {}})).substr(0, 200));
  }
}

TEST(Synth, VocabulariesOfTheProfiles) {
  const Dataset vg = synth::SceneGenerator(Profile::VgLike, 1).emptyDataset();
  EXPECT_GE(vg.classes.size(), 60);
  EXPECT_GE(vg.predicates.size(), 30);
  const Dataset robot = synth::SceneGenerator(Profile::TeresaLike, 1).emptyDataset();
  EXPECT_EQ(robot.predicates.size(), 8);
  auto onto = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  ASSERT_TRUE(onto);
  const SceneBinding b = SceneBinding::bind(*onto, robot.classes, robot.predicates);
  EXPECT_TRUE(b.problems.empty()) << b.problems.front();
  int absent = 0;  // source classes the robot never sees
  for (const std::string& c : vg.classes.names()) absent += !robot.classes.find(c);
  EXPECT_GE(absent, 30);
}

TEST(Synth, RobotScenesBreakNoAxiom) {
  auto onto = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  ASSERT_TRUE(onto);
  const Dataset ds = synth::SceneGenerator(Profile::TeresaLike, 11).dataset(300);
  const Reasoner reasoner(*onto, SceneBinding::bind(*onto, ds.classes, ds.predicates));
  const auto found = checkDataset(reasoner, ds);
  EXPECT_TRUE(found.empty()) << violationsText(found, reasoner.binding());
}

TEST(Synth, TheShapeOfThePapersDatasets) {
  const Dataset vg = synth::SceneGenerator(Profile::VgLike, 1).dataset(1000);
  const Dataset robot = synth::SceneGenerator(Profile::TeresaLike, 1).dataset(1000);
  const DatasetStats sv = computeStats(vg), sr = computeStats(robot);
  std::printf("%s", statsTable({{"vg-like", sv}, {"teresa-like", sr}}).c_str());
  EXPECT_GT(sv.percentPairsAnnotated, 6.0);
  EXPECT_LT(sv.percentPairsAnnotated, 12.0);
  EXPECT_GE(sv.tripletsPerImage, 4.0);
  EXPECT_LE(sv.tripletsPerImage, 7.0);
  EXPECT_GE(sr.percentPairsAnnotated, 15.0);
  EXPECT_LE(sr.percentPairsAnnotated, 25.0);
  EXPECT_GE(sr.tripletsPerImage, 15.0);
  EXPECT_LE(sr.tripletsPerImage, 25.0);
  for (int p = 0; p < robot.predicates.size(); ++p) EXPECT_GT(sr.imagesPerPredicate[static_cast<size_t>(p)], 50u) << robot.predicates.name(p);
  // The source uses many wordings, some of them aliases of one relation.
  int used = 0;
  for (size_t n : sv.tripletsPerPredicate) used += n > 0;
  EXPECT_GE(used, 30);
}

TEST(Synth, BoxesLieInTheImage) {
  const Dataset ds = synth::SceneGenerator(Profile::VgLike, 5).dataset(200);
  for (const SceneGraph& g : ds.images)
    for (const SceneObject& o : g.objects) {
      EXPECT_GE(o.box.x, 0);
      EXPECT_GE(o.box.y, 0);
      EXPECT_GT(o.box.w, 0);
      EXPECT_GT(o.box.h, 0);
      EXPECT_LE(o.box.x + o.box.w, 640);
      EXPECT_LE(o.box.y + o.box.h, 480);
    }
}

}  // namespace
}  // namespace ogsgg
