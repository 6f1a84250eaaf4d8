// The synthetic world: deterministic, ontology-clean robot scenes, and the shape of the paper's datasets.

#include "core/synth/scene_generator.h"

#include <cstdio>
#include <set>

#include <gtest/gtest.h>

#include "core/ontology/dataset_reasoning.h"
#include "core/pipeline/dataset_stats.h"
#include "core/pipeline/predicate_map.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/synth/renderer.h"
#include "core/synth/vg_annotation.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using synth::Profile;

TEST(Synth, SameSeedSameBytes) {
  for (Profile p : {Profile::TeresaLike, Profile::VgLike, Profile::VgLikeClean}) {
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
  EXPECT_EQ(vg.classes.size(), 150);  // as VG-SGG
  EXPECT_EQ(vg.predicates.names(), synth::vgSggPredicates());
  EXPECT_EQ(vg.predicates.size(), 50);
  const Dataset clean = synth::SceneGenerator(Profile::VgLikeClean, 1).emptyDataset();
  EXPECT_GE(clean.classes.size(), 60);
  EXPECT_GE(clean.predicates.size(), 30);
  for (int c = 0; c < clean.classes.size(); ++c) EXPECT_EQ(vg.classes.name(c), clean.classes.name(c));  // same indices
  for (const char* name : {"vg-like", "vg-like-clean", "teresa-like"}) EXPECT_STREQ(synth::profileName(*synth::parseProfile(name)), name);
  EXPECT_FALSE(synth::parseProfile("vg"));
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
  const Dataset vg = synth::SceneGenerator(Profile::VgLikeClean, 1).dataset(1000);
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

// The vg-like source meets the shape docs/results.md states for it (VG-SGG's, Table 2 of the paper and
// VG-SGG's predicate distribution), on 5,000 images.
TEST(Synth, VgLikeHasVgSggsShape) {
  const Dataset vg = synth::SceneGenerator(Profile::VgLike, 1).dataset(5000);
  const DatasetStats st = computeStats(vg);
  std::printf("%s", statsTable({{"vg-like", st}}).c_str());
  // Per image (VG-SGG: 6.73 connected objects, 5.46 triplets, 5.15 annotated pairs, 9.11% of pairs annotated).
  EXPECT_GE(st.connectedObjectsPerImage, 6.0);
  EXPECT_LE(st.connectedObjectsPerImage, 8.0);
  EXPECT_GE(st.tripletsPerImage, 4.5);
  EXPECT_LE(st.tripletsPerImage, 6.5);
  EXPECT_GE(st.annotatedPairsPerImage, 4.3);
  EXPECT_LE(st.annotatedPairsPerImage, 6.2);
  EXPECT_GE(st.percentPairsAnnotated, 6.0);
  EXPECT_LE(st.percentPairsAnnotated, 13.0);
  // The long tail: the top three predicates hold 55-70% of the triplets (VG-SGG: on, has, wearing, ~60%),
  // and at least 55% of the predicates have under 1% each (VG-SGG: ~70%).
  std::vector<size_t> counts = st.tripletsPerPredicate;
  std::sort(counts.rbegin(), counts.rend());
  const double total = static_cast<double>(st.triplets);
  const double top3 = static_cast<double>(counts[0] + counts[1] + counts[2]) / total;
  const double rare = static_cast<double>(std::count_if(counts.begin(), counts.end(), [&](size_t n) { return n < 0.01 * total; })) / 50.0;
  std::printf("top three %.3f, predicates under 1%% %.3f\n", top3, rare);
  EXPECT_GE(top3, 0.55);
  EXPECT_LE(top3, 0.70);
  EXPECT_GE(rare, 0.55);
  EXPECT_LE(rare, 0.85);
  std::vector<std::pair<size_t, std::string>> ranked;
  for (int p = 0; p < vg.predicates.size(); ++p) ranked.push_back({st.tripletsPerPredicate[static_cast<size_t>(p)], vg.predicates.name(p)});
  std::sort(ranked.rbegin(), ranked.rend());
  EXPECT_EQ(ranked[0].second, "on");
  for (size_t i = 0; i < 4; ++i) EXPECT_TRUE(ranked[i].second == "has" || ranked[i].second == "wearing" || ranked[i].second == "of" || ranked[i].second == "on") << ranked[i].second;
  // Unmappable: 45-65% of the triplets have a predicate the robot map (resources/maps/vg-teresa.toml) leaves out.
  auto map = readNameMap(test::repoPath("resources/maps/vg-teresa.toml"), "teresa", "predicate_map");
  ASSERT_TRUE(map) << map.error().what();
  std::set<std::string> mapped;
  for (const MapEntry& e : map->entries) mapped.insert(e.sources.begin(), e.sources.end());
  size_t unmappable = 0;
  for (int p = 0; p < vg.predicates.size(); ++p)
    if (!mapped.count(vg.predicates.name(p))) unmappable += st.tripletsPerPredicate[static_cast<size_t>(p)];
  std::printf("unmappable %.3f\n", static_cast<double>(unmappable) / total);
  EXPECT_GE(unmappable / total, 0.45);
  EXPECT_LE(unmappable / total, 0.65);
  // Indoors and outdoors, the robot's classes a minority of the annotated objects (at most 30%).
  const Dataset robot = synth::SceneGenerator(Profile::TeresaLike, 1).emptyDataset();
  size_t objects = 0, robotObjects = 0, outdoor = 0;
  for (const SceneGraph& g : vg.images)
    for (const SceneObject& o : g.objects) {
      ++objects;
      robotObjects += robot.classes.find(vg.classes.name(o.cls)).has_value();
    }
  for (size_t i = 0; i < 500; ++i) outdoor += synth::SceneGenerator(Profile::VgLike, 1).scene(i).world.outdoor;
  EXPECT_LE(static_cast<double>(robotObjects) / static_cast<double>(objects), 0.30);
  EXPECT_GE(outdoor, 150u);
  EXPECT_LE(outdoor, 250u);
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
