// Agreement between annotators on published and hand-computed cases: Krippendorff's example, Cohen's and Fleiss' κ,
// maximum-weight matching where a greedy one fails and with ties, and two annotators of one image whose triplets
// restate each other (every value below is worked out in the comments); merge policies and their conflicts.

#include <cmath>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/curate/agreement.h"
#include "core/curate/annotation_diff.h"
#include "core/curate/box_matching.h"
#include "core/curate/reliability.h"
#include "core/ontology/rdf_graph.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

TEST(Reliability, KrippendorffsPublishedNominalExample) {
  // Krippendorff (2011), "Computing Krippendorff's alpha-reliability": 4 observers, 12 units, missing values.
  const std::optional<int> _;
  const std::vector<std::vector<std::optional<int>>> byCoder{
      {1, 2, 3, 3, 2, 1, 4, 1, 2, _, _, _},
      {1, 2, 3, 3, 2, 2, 4, 1, 2, 5, _, 3},
      {_, 3, 3, 3, 2, 3, 4, 2, 2, 5, 1, _},
      {1, 2, 3, 3, 2, 4, 4, 1, 2, 5, 1, _},
  };
  std::vector<CodedUnit> units(12);
  for (size_t u = 0; u < 12; ++u)
    for (const auto& coder : byCoder) units[u].push_back(coder[u]);
  const Alpha a = krippendorffAlpha(units);
  EXPECT_NEAR(a.alpha, 0.743, 0.0005);
  EXPECT_DOUBLE_EQ(a.pairable, 40);  // unit 12 has one value: not pairable
  EXPECT_EQ(a.units, 11u);
  // Interval metric on the same data: the paper's 0.849.
  EXPECT_NEAR(krippendorffAlpha(units, [](int c, int k) { return double(c - k) * double(c - k); }).alpha, 0.849, 0.0005);
}

TEST(Reliability, IdenticalUnitsCountedWithoutListing) {
  // Ten units both coders call 0, listed or counted, give the same α.
  std::vector<CodedUnit> units{{1, 0}, {1, 1}, {0, 1}};
  Coincidences c;
  for (const CodedUnit& u : units) c.addUnit({*u[0], *u[1]});
  c.addIdentical(0, 2, 10);
  for (int i = 0; i < 10; ++i) units.push_back({0, 0});
  EXPECT_NEAR(c.alpha().alpha, krippendorffAlpha(units).alpha, 1e-12);
}

TEST(Reliability, CohensKappa) {
  // 10 items: both yes 4, A yes B no 1, A no B yes 2, both no 3. p_o = 0.7, p_e = 0.5·0.6 + 0.5·0.4 = 0.5, κ = 0.4.
  std::vector<std::pair<int, int>> pairs;
  for (auto [a, b, n] : std::vector<std::tuple<int, int, int>>{{1, 1, 4}, {1, 0, 1}, {0, 1, 2}, {0, 0, 3}})
    for (int i = 0; i < n; ++i) pairs.emplace_back(a, b);
  EXPECT_NEAR(cohenKappa(pairs), 0.4, 1e-12);
  EXPECT_DOUBLE_EQ(cohenKappa({{2, 2}, {2, 2}}), 1.0);  // one category, always agreed
}

TEST(Reliability, FleissKappa) {
  // Fleiss' worked example (10 subjects, 14 raters, 5 categories): κ = 0.210.
  const std::vector<std::vector<int>> counts{{0, 0, 0, 0, 14}, {0, 2, 6, 4, 2}, {0, 0, 3, 5, 6}, {0, 3, 9, 2, 0}, {2, 2, 8, 1, 1},
                                             {7, 7, 0, 0, 0},  {3, 2, 6, 3, 0}, {2, 5, 3, 2, 2}, {6, 5, 2, 1, 0}, {0, 2, 2, 3, 7}};
  EXPECT_NEAR(*fleissKappa(counts), 0.210, 0.0005);
  EXPECT_FALSE(fleissKappa({{1, 1}, {3, 0}}));  // raters per unit differ
}

TEST(BoxMatching, MaximumWeightWhereGreedyFails) {
  // Greedy takes 0.9 and leaves row 1 alone (0.9); the best total is 0.8 + 0.85.
  const std::vector<int> m = maxWeightMatching({{0.9, 0.8}, {0.85, 0.0}});
  EXPECT_EQ(m, (std::vector<int>{1, 0}));
  // Rectangular, and a row with no edge.
  EXPECT_EQ(maxWeightMatching({{0, 0, 0.5}, {0, 0, 0}}), (std::vector<int>{2, -1}));
}

TEST(BoxMatching, TiesAndThresholdAndClasses) {
  // Two identical boxes each side: two matches of IoU 1, whichever way, the same on every run.
  const SceneObject a{0, {0, 0, 10, 10}, {}}, b{0, {0, 0, 10, 10}, {}};
  const auto m1 = matchBoxes({a, a}, {b, b}, 0.5, false), m2 = matchBoxes({a, a}, {b, b}, 0.5, false);
  ASSERT_EQ(m1.size(), 2u);
  EXPECT_EQ(m1[0].b + m1[1].b, 1);
  EXPECT_EQ(m1[0].b, m2[0].b);
  // IoU 0.818 (one pixel off on a 10-pixel side: 90 / 110) passes 0.5, not 0.9.
  const SceneObject off{0, {1, 0, 10, 10}, {}};
  ASSERT_EQ(matchBoxes({a}, {off}, 0.5, false).size(), 1u);
  EXPECT_NEAR(matchBoxes({a}, {off}, 0.5, false)[0].iou, 90.0 / 110.0, 1e-12);
  EXPECT_TRUE(matchBoxes({a}, {off}, 0.9, false).empty());
  // Class-aware: another class is no edge.
  const SceneObject other{1, {0, 0, 10, 10}, {}};
  EXPECT_TRUE(matchBoxes({a}, {other}, 0.5, true).empty());
  EXPECT_EQ(matchBoxes({a}, {other}, 0.5, false).size(), 1u);
}

// on / under inverse, sitting on ⊑ on, next to symmetric, holding; no domains or ranges (C allows every cell).
constexpr const char* kTurtle = R"(
@prefix : <http://ex.org/t#> .
@prefix owl: <http://www.w3.org/2002/07/owl#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
:Person a owl:Class ; rdfs:label "person" .
:Chair a owl:Class ; rdfs:label "chair" .
:Cup a owl:Class ; rdfs:label "cup" .
:Table a owl:Class ; rdfs:label "table" .
:on a owl:ObjectProperty ; rdfs:label "on" ; owl:inverseOf :under .
:under a owl:ObjectProperty ; rdfs:label "under" .
:sittingOn a owl:ObjectProperty ; rdfs:label "sitting on" ; rdfs:subPropertyOf :on .
:nextTo a owl:ObjectProperty, owl:SymmetricProperty ; rdfs:label "next to" .
:holding a owl:ObjectProperty ; rdfs:label "holding" .
)";

class Agreement : public ::testing::Test {
 protected:
  void SetUp() override {
    RdfGraph graph;
    ASSERT_TRUE(graph.addText(kTurtle, "t.ttl", {RdfSyntax::Turtle, "http://ex.org/t"}));
    auto o = Ontology::fromGraph(graph);
    ASSERT_TRUE(o) << o.error().what();
    onto = std::make_unique<Ontology>(std::move(o).value());
    vocab.classes = Vocabulary({"person", "chair", "cup", "table"});
    vocab.predicates = Vocabulary({"on", "under", "sitting on", "next to", "holding"});
    // A: person 0, chair 1, cup 2, table 3; person sitting on chair, cup on table, person next to chair.
    Dataset a = vocab;
    a.images = {{"1", 100, 20, {{0, {0, 0, 10, 10}, {}}, {1, {20, 0, 10, 10}, {}}, {2, {40, 0, 10, 10}, {}}, {3, {60, 0, 10, 10}, {}}},
                 {{0, p("sitting on"), 1}, {2, p("on"), 3}, {0, p("next to"), 1}}, {}}};
    // B, in another order and two boxes a pixel off: table under cup, person on chair, chair next to person.
    Dataset b = vocab;
    b.images = {{"1", 100, 20, {{3, {61, 0, 10, 10}, {}}, {2, {40, 1, 10, 10}, {}}, {1, {20, 0, 10, 10}, {}}, {0, {0, 0, 10, 10}, {}}},
                 {{0, p("under"), 1}, {3, p("on"), 2}, {2, p("next to"), 3}}, {}}};
    annotators = {{"A", a}, {"B", b}};
  }
  int p(const std::string& name) const { return *vocab.predicates.find(name); }

  std::unique_ptr<Ontology> onto;
  Dataset vocab;
  std::vector<AnnotatorDataset> annotators;
};

TEST_F(Agreement, TwoAnnotatorsWhoRestateEachOther) {
  auto r = measureAgreement(annotators, *onto);
  ASSERT_TRUE(r) << r.error().what();
  ASSERT_EQ(r->pairs.size(), 1u);
  const PairAgreement& x = r->pairs[0];
  EXPECT_EQ(x.images, 1u);
  EXPECT_EQ(x.matched, 4u);
  EXPECT_DOUBLE_EQ(x.boxF1, 1.0);
  EXPECT_NEAR(x.meanIou, (2 + 2 * 90.0 / 110.0) / 4, 1e-12);
  // Classes: p_o = 1, p_e = 4 · (1/4)² = 1/4: κ = 1.
  EXPECT_EQ(r->classKappaName, "Cohen");
  EXPECT_DOUBLE_EQ(r->classKappa, 1.0);
  // Literally nothing agrees. Implied: B's three are all implied by A's (on ⊒ sitting on, the inverse, symmetry);
  // of A's three, B implies two (not "sitting on"): recall 2/3, precision 1, F1 = 2 · (2/3) / (5/3) = 0.8.
  EXPECT_EQ(x.agreedA + x.agreedB, 0u);
  EXPECT_DOUBLE_EQ(x.tripletF1, 0.0);
  EXPECT_EQ(x.impliedAgreedA, 2u);
  EXPECT_EQ(x.impliedAgreedB, 3u);
  EXPECT_NEAR(x.impliedTripletF1, 0.8, 1e-12);
  // α over the candidate units: 4 groups, 12 ordered pairs, 5 predicates (C allows all): 60 units, both judge each.
  EXPECT_EQ(r->units, 60u);
  // Literal: 6 units stated by one only, 54 by neither. o_00 = 108, o_01 = o_10 = 6; n_0 = 114, n_1 = 6, n = 120;
  // α = 1 − (n − 1) · 12 / (2 · 114 · 6).
  EXPECT_NEAR(r->alpha, 1 - 119.0 * 12 / (2 * 114 * 6), 1e-12);
  // Implied: 7 units stated (6 by both, 1, "sitting on", by A only), 53 by neither: o_11 = 12, o_10 = o_01 = 1,
  // o_00 = 106; n_1 = 13, n_0 = 107: α = 1 − 119 · 2 / (2 · 107 · 13).
  EXPECT_NEAR(r->impliedAlpha, 1 - 119.0 * 2 / (2 * 107 * 13), 1e-12);
  EXPECT_GT(r->impliedAlpha, r->alpha);
  // Graded: the one unit they differ on is (person, sitting on, chair): A "sitting on", B its super-property "on"
  // (distance ½). Values: on 7, sitting on 1, under 4, next to 4, none 104 (n = 120);
  // D_o ∝ 2 · ½ = 1, D_e ∝ n² − Σ n_c² − (2 · 1 · 7 · ½) = 14400 − 10898 − 7 = 3495: α = 1 − 119 / 3495.
  EXPECT_NEAR(r->gradedAlpha, 1 - 119.0 / 3495, 1e-12);
  // Per image: one image; its differences: the one unit A states that B does not imply.
  ASSERT_EQ(r->perImage.size(), 1u);
  EXPECT_EQ(r->perImage[0].differences, 1u);
  EXPECT_NEAR(r->perImage[0].tripletF1, 0.8, 1e-12);
  // Per predicate: "sitting on" is where they differ.
  for (const PredicateAgreement& q : r->perPredicate) {
    EXPECT_EQ(q.units, 12u) << q.predicate;
    if (q.predicate == "sitting on") EXPECT_LT(q.alpha, 0.5);
    if (q.predicate == "next to" || q.predicate == "under") EXPECT_DOUBLE_EQ(q.alpha, 1.0) << q.predicate;
  }
}

TEST_F(Agreement, MergePoliciesAndTheirConflicts) {
  // A draws a fifth box nobody else sees.
  annotators[0].dataset.images[0].objects.push_back({2, {80, 0, 10, 10}, {}});
  auto majority = mergeAnnotations(annotators, *onto, MergePolicy::Majority);
  ASSERT_TRUE(majority) << majority.error().what();
  const SceneGraph& m = majority->merged.images.at(0);
  EXPECT_EQ(m.objects.size(), 4u);  // the lone cup is dropped (1 of 2 is no majority)
  // Both imply cup on table, person on chair, person next to chair; "sitting on" only A: one statement of each fact.
  std::set<std::string> said;
  for (const Triplet& t : m.triplets)
    said.insert(objectLabel(majority->merged.classes, m, t.s) + " " + majority->merged.predicates.name(t.p) + " " + objectLabel(majority->merged.classes, m, t.o));
  EXPECT_EQ(said, (std::set<std::string>{"cup 1 on table 1", "person 1 next to chair 1", "person 1 on chair 1"}));
  ASSERT_EQ(majority->conflicts.size(), 2u);
  EXPECT_EQ(majority->conflicts[0].what, "box");
  EXPECT_EQ(majority->conflicts[0].decision, "dropped");
  EXPECT_EQ(majority->conflicts[1].what, "triplet");
  EXPECT_EQ(majority->conflicts[1].predicate, "sitting on");
  EXPECT_EQ(majority->conflicts[1].decision, "dropped");
  EXPECT_THAT(majority->conflicts[1].said, ::testing::ElementsAre("A: stated", "B: not stated"));
  // Union: the fifth box, and "sitting on" in place of the "on" it implies.
  auto all = mergeAnnotations(annotators, *onto, MergePolicy::Union);
  ASSERT_TRUE(all);
  const SceneGraph& u = all->merged.images.at(0);
  EXPECT_EQ(u.objects.size(), 5u);
  said.clear();
  for (const Triplet& t : u.triplets)
    said.insert(objectLabel(all->merged.classes, u, t.s) + " " + all->merged.predicates.name(t.p) + " " + objectLabel(all->merged.classes, u, t.o));
  EXPECT_EQ(said, (std::set<std::string>{"cup 1 on table 1", "person 1 next to chair 1", "person 1 sitting on chair 1"}));
  EXPECT_EQ(all->conflicts[1].decision, "kept");
  // Intersection of two is the majority of two.
  auto both = mergeAnnotations(annotators, *onto, MergePolicy::Intersection);
  ASSERT_TRUE(both);
  EXPECT_EQ(both->merged.images[0].triplets.size(), 3u);
  // Merged boxes are the mean of their members: the table at x = 60.5.
  bool table = false;
  for (const SceneObject& o : m.objects) table = table || (o.cls == *majority->merged.classes.find("table") && o.box.x == 60.5);
  EXPECT_TRUE(table);
}

TEST_F(Agreement, ThreeAnnotatorsFleissAndAClassConflict) {
  // C agrees with A, but calls the cup a table.
  Dataset c = annotators[0].dataset;
  c.images[0].objects[2].cls = *vocab.classes.find("table");
  annotators.push_back({"C", c});
  auto r = measureAgreement(annotators, *onto);
  ASSERT_TRUE(r) << r.error().what();
  EXPECT_EQ(r->pairs.size(), 3u);
  EXPECT_EQ(r->classKappaName, "Fleiss");
  // The four groups every annotator drew: person ×3, chair ×3, cup/cup/table, table ×3 (classes person, chair, cup, table).
  EXPECT_EQ(r->classKappaItems, 4u);
  EXPECT_NEAR(r->classKappa, *fleissKappa({{3, 0, 0, 0}, {0, 3, 0, 0}, {0, 0, 2, 1}, {0, 0, 0, 3}}), 1e-12);
  auto merged = mergeAnnotations(annotators, *onto, MergePolicy::Majority);
  ASSERT_TRUE(merged);
  bool conflict = false;
  for (const MergeConflict& x : merged->conflicts)
    if (x.what == "class") conflict = x.decision == "class cup" && x.said == std::vector<std::string>{"A: cup", "B: cup", "C: table"};
  EXPECT_TRUE(conflict);
  // Now "sitting on" has two of three: the majority keeps it.
  std::set<std::string> preds;
  for (const Triplet& t : merged->merged.images[0].triplets) preds.insert(merged->merged.predicates.name(t.p));
  EXPECT_TRUE(preds.count("sitting on"));
  // Each annotator against the majority: B, who wrote "on" for "sitting on", is rated lowest on triplets.
  ASSERT_EQ(r->perAnnotator.size(), 3u);
  EXPECT_LT(r->perAnnotator[1].tripletF1, r->perAnnotator[0].tripletF1);
  EXPECT_DOUBLE_EQ(r->perAnnotator[0].tripletF1, 1.0);
}

TEST_F(Agreement, TwoAnnotationsOfAnImageComparedAndSettled) {
  Dataset mine = annotators[0].dataset;
  const Dataset& theirs = annotators[1].dataset;
  mine.images[0].objects.push_back({2, {80, 0, 10, 10}, {}});  // a second cup, mine only
  const AnnotationComparer comparer(*onto);
  auto compare = [&] { return comparer.compare(mine.images[0], mine.classes, mine.predicates, theirs.images[0], theirs.classes, theirs.predicates); };
  AnnotationComparison c = compare();
  // cup on table / table under cup and person next to chair / chair next to person are the same facts: no difference.
  // The person and the chair: mine "sitting on", theirs "on" (which "sitting on" implies, but not the other way).
  ASSERT_EQ(c.differences.size(), 2u);
  const ImageDifference box = c.differences[0];
  EXPECT_EQ(box.kind, ImageDifference::Kind::BoxOnlyMine);
  EXPECT_EQ(box.text, "cup 2: only mine");
  const ImageDifference pred = c.differences[1];
  EXPECT_EQ(pred.kind, ImageDifference::Kind::PredicatesDiffer);
  EXPECT_EQ(pred.text, "person 1 – chair 1: mine person 1 sitting on chair 1; theirs person 1 on chair 1");
  EXPECT_EQ(pred.myTriplets, (std::vector<Triplet>{{0, p("sitting on"), 1}}));
  // Theirs: "on" replaces "sitting on"; then only the box differs, and Neither drops it.
  mine.images[0] = settleDifference(mine.images[0], mine.classes, mine.predicates, theirs.images[0], theirs.classes, theirs.predicates, pred, SettleChoice::Theirs);
  EXPECT_TRUE(mine.images[0].hasTriplet({0, p("on"), 1}));
  EXPECT_FALSE(mine.images[0].hasTriplet({0, p("sitting on"), 1}));
  c = compare();
  ASSERT_EQ(c.differences.size(), 1u);
  EXPECT_EQ(c.differences[0].key, box.key);  // the same box, the same key
  mine.images[0] = settleDifference(mine.images[0], mine.classes, mine.predicates, theirs.images[0], theirs.classes, theirs.predicates, c.differences[0],
                                    SettleChoice::Neither);
  c = compare();
  EXPECT_TRUE(c.differences.empty());
  EXPECT_DOUBLE_EQ(c.boxF1, 1.0);
  EXPECT_DOUBLE_EQ(c.tripletF1, 1.0);
  // A class they gave differently: theirs takes their class; Both adds their box beside mine.
  Dataset other = theirs;
  other.images[0].objects[2].cls = *vocab.classes.find("table");  // their chair is a table
  c = comparer.compare(mine.images[0], mine.classes, mine.predicates, other.images[0], other.classes, other.predicates);
  ASSERT_EQ(c.differences.size(), 1u);
  EXPECT_EQ(c.differences[0].kind, ImageDifference::Kind::ClassDiffers);
  EXPECT_EQ(c.differences[0].text, "chair 1: mine chair, theirs table");
  const SceneGraph taken = settleDifference(mine.images[0], mine.classes, mine.predicates, other.images[0], other.classes, other.predicates, c.differences[0],
                                            SettleChoice::Theirs);
  EXPECT_EQ(taken.objects[1].cls, *vocab.classes.find("table"));
  const SceneGraph both = settleDifference(mine.images[0], mine.classes, mine.predicates, other.images[0], other.classes, other.predicates, c.differences[0],
                                           SettleChoice::Both);
  EXPECT_EQ(both.objects.size(), mine.images[0].objects.size() + 1);
  // A box only theirs, taken: it is added with their class, a name my vocabulary lacks added to it.
  other.images[0].objects.push_back({0, {0, 15, 5, 5}, {}});
  other.classes = Vocabulary({"robot", "cup", "chair", "table"});  // their class 0 is a robot
  c = comparer.compare(mine.images[0], mine.classes, mine.predicates, other.images[0], other.classes, other.predicates);
  const auto added = std::find_if(c.differences.begin(), c.differences.end(), [](const ImageDifference& d) { return d.kind == ImageDifference::Kind::BoxOnlyTheirs; });
  ASSERT_NE(added, c.differences.end());
  const SceneGraph withRobot = settleDifference(mine.images[0], mine.classes, mine.predicates, other.images[0], other.classes, other.predicates, *added,
                                                SettleChoice::Theirs);
  EXPECT_EQ(mine.classes.name(withRobot.objects.back().cls), "robot");
}

TEST_F(Agreement, ImagesOfOneAnnotatorAreCountedAndLeftOut) {
  annotators[1].dataset.images.push_back({"2", 10, 10, {{0, {0, 0, 5, 5}, {}}}, {}, {}});
  auto r = measureAgreement(annotators, *onto);
  ASSERT_TRUE(r);
  EXPECT_EQ(r->images, 1u);
  EXPECT_EQ(r->single, 1u);
  EXPECT_EQ(r->perImage.size(), 1u);
  // Two annotators are needed, and one name once.
  EXPECT_FALSE(measureAgreement({annotators[0]}, *onto));
  auto twice = measureAgreement({annotators[0], annotators[0]}, *onto);
  ASSERT_FALSE(twice);
  EXPECT_THAT(twice.error().what(), HasSubstr("\"A\" is given twice"));
}

}  // namespace
}  // namespace ogsgg
