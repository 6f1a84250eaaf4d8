// Predicate maps in the paper's TOML format, class maps, and the mapping step of the filter.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/pipeline/dataset_filter.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

// Visual Genome's 50 VG-SGG predicates (Xu et al. 2017).
const std::vector<std::string> kVgPredicates = {
    "above", "across", "against", "along", "and", "at", "attached to", "behind", "belonging to", "between",
    "carrying", "covered in", "covering", "eating", "flying in", "for", "from", "growing on", "hanging from", "has",
    "holding", "in", "in front of", "laying on", "looking at", "lying on", "made of", "mounted on", "near", "of",
    "on", "on back of", "over", "painted on", "parked on", "part of", "playing", "riding", "says", "sitting on",
    "standing on", "to", "under", "using", "walking in", "walking on", "watching", "wearing", "wears", "with"};

// Run with our ontologies/teresa.owl and with the paper's TeleportaOnto.owl (skipped when ../shared is absent).
class TeresaMap : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    std::string path = test::repoPath(GetParam());
    if (GetParam() == "TeleportaOnto.owl") {
      path = test::referencePath(GetParam());
      if (path.empty()) GTEST_SKIP() << "../shared/reference/TeleportaOnto.owl is absent (not part of the repo)";
    }
    auto o = Ontology::load(path);
    ASSERT_TRUE(o);
    onto = std::make_unique<Ontology>(std::move(o).value());
    source.predicates = Vocabulary(kVgPredicates);
    source.classes = Vocabulary({"man", "person", "chair", "table", "cup", "shirt", "window"});
  }
  Result<PredicateMap> paperMap() {
    const std::string config = test::referencePath("og-sgg-config.toml");
    auto table = config.empty() ? parseNameMap(kTeresaMap, "map.toml", "teresa", "predicate_map")
                                : readNameMap(config, "teresa", "predicate_map");
    if (!table) return table.error();
    return PredicateMap::bind(*table, *onto, source.predicates);
  }
  SceneGraph image(std::vector<int> classes, std::vector<Triplet> triplets) {
    SceneGraph g;
    g.id = std::to_string(++nextId);
    g.width = 640;
    g.height = 480;
    for (int c : classes) g.objects.push_back({c, {1, 1, 10, 10}});
    g.triplets = std::move(triplets);
    return g;
  }
  int vg(const std::string& name) { return *source.predicates.find(name); }
  int cls(const std::string& name) { return *source.classes.find(name); }

  // The [teresa.predicate_map] of the paper's config.toml, for when ../shared is absent.
  static constexpr const char* kTeresaMap = R"([teresa.predicate_map]
"in front of" = [ "in front of" ]
"next to"     = [ "near" ]
"below"       = [ "under" ]
"behind"      = [ "behind" ]
"on top of"   = [ "above", "laying on", "mounted on", "on", "over" ]
"holding"     = [ "carrying", "holding" ]
"sitting at"  = [ "sitting on" ]
"sitting on"  = [ "sitting on" ]
)";

  std::unique_ptr<Ontology> onto;
  Dataset source;
  int nextId = 0;
};

TEST_P(TeresaMap, ThePapersMapBinds) {
  auto map = paperMap();
  ASSERT_TRUE(map) << map.error().what();
  EXPECT_EQ(map->targets.names(), (std::vector<std::string>{"in front of", "next to", "below", "behind", "on top of", "holding",
                                                            "sitting at", "sitting on"}));
  EXPECT_EQ(map->targetsOf[vg("on")], std::vector<int>{4});
  EXPECT_EQ(map->targetsOf[vg("sitting on")].size(), 2u);
  EXPECT_TRUE(map->targetsOf[vg("wearing")].empty());
  ASSERT_EQ(map->warnings.size(), 1u);
  EXPECT_THAT(map->warnings[0], HasSubstr("\"sitting on\" is listed under sitting at and sitting on"));
}

TEST_P(TeresaMap, UnknownNamesAreAllNamed) {
  auto table = parseNameMap("[teresa.predicate_map]\n\"hovering over\" = [\"over\"]\n\"next to\" = [\"near\", \"beside\", \"by\"]\n",
                            "bad.toml", "teresa", "predicate_map");
  ASSERT_TRUE(table);
  auto map = PredicateMap::bind(*table, *onto, source.predicates);
  ASSERT_FALSE(map);
  EXPECT_EQ(map.error().what(),
            "bad.toml: [teresa.predicate_map]: not ontology predicates: \"hovering over\"; not in the source dataset's predicates: "
            "\"beside\", \"by\"");
}

TEST_P(TeresaMap, MissingTableAndSyntaxErrors) {
  auto missing = parseNameMap("[ai2thor.predicate_map]\n\"near\" = [\"near\"]\n", "c.toml", "teresa", "predicate_map");
  ASSERT_FALSE(missing);
  EXPECT_EQ(missing.error().what(), "c.toml: has no [teresa.predicate_map] table (it has [ai2thor.predicate_map])");
  auto broken = parseNameMap("[teresa.predicate_map]\n\"near\" = [\"near\"\n", "c.toml", "teresa", "predicate_map");
  ASSERT_FALSE(broken);
  EXPECT_EQ(broken.error().line, 2);
  EXPECT_THAT(broken.error().message, HasSubstr("is not valid TOML"));
  auto notList = parseNameMap("[teresa.predicate_map]\n\"near\" = \"near\"\n", "c.toml", "teresa", "predicate_map");
  ASSERT_FALSE(notList);
  EXPECT_THAT(notList.error().what(), HasSubstr("c.toml:2: [teresa.predicate_map] \"near\" must be a list of names"));
}

TEST_P(TeresaMap, AmbiguousSourceGoesWhereDomainAndRangeAdmitIt) {
  auto map = paperMap();
  ASSERT_TRUE(map);
  const ClassBinding classes = ClassBinding::byLabel(*onto, source.classes);
  source.images = {image({cls("person"), cls("chair"), cls("table")}, {{0, vg("sitting on"), 1}, {0, vg("sitting on"), 2}})};
  FilterReport report;
  const Dataset out = mapPredicates(source, *map, onto.get(), &classes, {}, {}, &report);
  ASSERT_EQ(out.images.size(), 1u);
  const int sittingOn = *out.predicates.find("sitting on"), sittingAt = *out.predicates.find("sitting at");
  EXPECT_EQ(out.images[0].triplets, (std::vector<Triplet>{{0, sittingOn, 1}, {0, sittingAt, 2}}));
  EXPECT_EQ(report.ambiguousResolvedByClasses, 2u);
}

TEST_P(TeresaMap, PolicyDecidesWhenClassesDoNot) {
  auto map = paperMap();
  ASSERT_TRUE(map);
  // "man" is no ontology class: the pair's classes cannot decide.
  source.images = {image({cls("man"), cls("chair")}, {{0, vg("sitting on"), 1}})};
  const ClassBinding classes = ClassBinding::byLabel(*onto, source.classes);
  const int sittingAt = *map->targets.find("sitting at"), sittingOn = *map->targets.find("sitting on");
  MappingOptions all, first, drop;
  first.ambiguous = AmbiguousPolicy::First;
  drop.ambiguous = AmbiguousPolicy::Drop;
  EXPECT_EQ(mapPredicates(source, *map, onto.get(), &classes, all).images[0].triplets,
            (std::vector<Triplet>{{0, sittingAt, 1}, {0, sittingOn, 1}}));
  EXPECT_EQ(mapPredicates(source, *map, onto.get(), &classes, first).images[0].triplets, (std::vector<Triplet>{{0, sittingAt, 1}}));
  FilterReport report;
  EXPECT_TRUE(mapPredicates(source, *map, onto.get(), &classes, drop, {}, &report).images.empty());
  EXPECT_EQ(report.droppedNoTriplets, 1u);
}

TEST_P(TeresaMap, UnmappedTripletsAndEmptyImagesDropButObjectsStay) {
  auto map = paperMap();
  ASSERT_TRUE(map);
  source.images = {image({cls("person"), cls("shirt"), cls("cup"), cls("table")}, {{0, vg("wearing"), 1}, {2, vg("on"), 3}}),
                   image({cls("person"), cls("shirt")}, {{0, vg("wearing"), 1}})};
  FilterReport report;
  const Dataset out = mapPredicates(source, *map, onto.get(), nullptr, {}, {2, {}}, &report);
  ASSERT_EQ(out.images.size(), 1u);
  EXPECT_EQ(out.images[0].objects.size(), 4u);
  EXPECT_EQ(out.images[0].triplets, (std::vector<Triplet>{{2, *out.predicates.find("on top of"), 3}}));
  EXPECT_EQ(report.tripletsIn, 3u);
  EXPECT_EQ(report.tripletsOut, 1u);
  EXPECT_EQ(report.droppedBySource[vg("wearing")], 2u);
  EXPECT_EQ(report.keptBySource[vg("on")], 1u);
  EXPECT_EQ(report.droppedNoTriplets, 1u);
}

TEST_P(TeresaMap, ClassMapAndEnforcedConstraints) {
  auto map = paperMap();
  ASSERT_TRUE(map);
  auto table = parseNameMap("[teresa.class_map]\nperson = [\"man\", \"person\"]\ncup = [\"cup\"]\ntable = [\"table\"]\nchair = [\"chair\"]\n",
                            "classes.toml", "teresa", "class_map");
  ASSERT_TRUE(table);
  auto classes = ClassBinding::fromMap(*table, *onto, source.classes);
  ASSERT_TRUE(classes) << classes.error().what();
  EXPECT_EQ(classes->boundCount(), 5u);
  // man holding cup: allowed; cup holding man: outside C; table on cup: outside C.
  source.images = {image({cls("man"), cls("cup"), cls("table")}, {{0, vg("holding"), 1}, {1, vg("holding"), 0}, {2, vg("on"), 1}})};
  MappingOptions enforce;
  enforce.enforceConstraints = true;
  FilterReport report;
  const Dataset out = mapPredicates(source, *map, onto.get(), &*classes, enforce, {}, &report);
  EXPECT_EQ(out.images[0].triplets, (std::vector<Triplet>{{0, *out.predicates.find("holding"), 1}}));
  EXPECT_EQ(report.droppedByConstraints, 2u);
  // Without the option the paper's behaviour: everything that maps is kept.
  EXPECT_EQ(mapPredicates(source, *map, onto.get(), &*classes, {}).images[0].triplets.size(), 3u);
  auto bad = parseNameMap("[teresa.class_map]\nsofa = [\"couch\"]\n", "classes.toml", "teresa", "class_map");
  ASSERT_TRUE(bad);
  auto badMap = ClassBinding::fromMap(*bad, *onto, source.classes);
  ASSERT_FALSE(badMap);
  EXPECT_THAT(badMap.error().message, HasSubstr("not ontology classes: \"sofa\"; not in the source dataset's classes: \"couch\""));
}

TEST_P(TeresaMap, ImageFiltersByTagAndClasses) {
  source.images = {image({cls("person"), cls("chair")}, {}), image({cls("window")}, {}), image({cls("cup")}, {})};
  source.images[0].tags["location"] = "indoors";
  source.images[1].tags["location"] = "outdoors";
  ImageFilter f;
  f.tagEquals = {{"location", "indoors"}};
  FilterReport r;
  EXPECT_EQ(filterImages(source, f, &r).images.size(), 1u);
  EXPECT_EQ(r.droppedByTag, 2u);
  ImageFilter classes;
  classes.withClasses = {"person", "cup"};
  classes.withoutClasses = {"chair"};
  const Dataset kept = filterImages(source, classes, &r);
  ASSERT_EQ(kept.images.size(), 1u);
  EXPECT_EQ(kept.images[0].id, source.images[2].id);
  ImageFilter unknown;
  unknown.withClasses = {"sofa"};
  auto s = unknown.check(source.classes);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().message, "not classes of the dataset: \"sofa\"");
}

INSTANTIATE_TEST_SUITE_P(Ontologies, TeresaMap, ::testing::Values("ontologies/teresa.owl", "TeleportaOnto.owl"),
                         [](const auto& info) { return info.param == "TeleportaOnto.owl" ? std::string("Teleporta") : std::string("Ours"); });

}  // namespace
}  // namespace ogsgg
