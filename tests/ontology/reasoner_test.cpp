// Closure (OG-SGG §3.2 augmentation) and violations on hand-made scenes, one per rule and kind.

#include "core/ontology/reasoner.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/ontology/turtle_fixture.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

// A scene builder over the teresa.owl vocabulary.
class TeresaScene : public ::testing::Test {
 protected:
  void SetUp() override {
    auto loaded = Ontology::load(test::repoPath("ontologies/teresa.owl"));
    ASSERT_TRUE(loaded) << loaded.error().what();
    onto = std::make_unique<Ontology>(std::move(loaded).value());
    classes = Vocabulary({"person", "chair", "table", "cup", "pen", "window", "plant"});
    predicates = Vocabulary({"on top of", "below", "behind", "in front of", "next to", "holding", "sitting at", "sitting on"});
    reasoner = std::make_unique<Reasoner>(*onto, SceneBinding::bind(*onto, classes, predicates));
    ASSERT_TRUE(reasoner->binding().problems.empty());
  }
  int object(const std::string& cls) {
    scene.objects.push_back({*classes.find(cls), {10, 10, 20, 20}});
    return static_cast<int>(scene.objects.size()) - 1;
  }
  Triplet t(int s, const std::string& p, int o) { return {s, *predicates.find(p), o}; }
  void add(int s, const std::string& p, int o) { scene.triplets.push_back(t(s, p, o)); }
  std::vector<Violation> violations() { return reasoner->violations(scene); }
  std::vector<Violation> ofKind(Violation::Kind k) {
    std::vector<Violation> out;
    for (auto& v : violations())
      if (v.kind == k) out.push_back(v);
    return out;
  }

  std::unique_ptr<Ontology> onto;
  Vocabulary classes, predicates;
  std::unique_ptr<Reasoner> reasoner;
  SceneGraph scene;
};

TEST_F(TeresaScene, InverseGivesTheOtherDirection) {
  const int cup = object("cup"), table = object("table");
  add(cup, "on top of", table);
  std::vector<Implication> why;
  const SceneGraph closed = reasoner->closure(scene, {}, &why);
  EXPECT_TRUE(closed.hasTriplet(t(table, "below", cup)));
  ASSERT_EQ(why.size(), 1u);
  EXPECT_EQ(why[0].rule, "inverse of on top of");
  EXPECT_EQ(why[0].kind, ImplicationRule::InverseOf);
  EXPECT_TRUE(why[0].reverses());
  EXPECT_STREQ(implicationRuleName(why[0].kind), "inverse");
  EXPECT_EQ(closed.triplets.size(), 2u);
}

TEST_F(TeresaScene, InverseDeclaredOnOneSideWorksBothWays) {
  const int a = object("chair"), b = object("window");
  add(a, "in front of", b);  // teresa.owl declares inverseOf on behind only
  EXPECT_TRUE(reasoner->closure(scene).hasTriplet(t(b, "behind", a)));
}

TEST_F(TeresaScene, SymmetricGivesTheReverse) {
  const int chair = object("chair"), table = object("table");
  add(chair, "next to", table);
  const SceneGraph closed = reasoner->closure(scene);
  EXPECT_TRUE(closed.hasTriplet(t(table, "next to", chair)));
  EXPECT_EQ(closed.triplets.size(), 2u);
}

TEST_F(TeresaScene, TransitiveChainsToAFixpointWithoutSelfLoops) {
  const int a = object("chair"), b = object("table"), c = object("plant"), d = object("window");
  add(a, "behind", b);
  add(b, "behind", c);
  add(c, "behind", d);
  add(d, "behind", a);  // a cycle: the paper's code would emit a behind a
  const SceneGraph closed = reasoner->closure(scene);
  for (int x : {a, b, c, d})
    for (int y : {a, b, c, d}) {
      EXPECT_EQ(closed.hasTriplet(t(x, "behind", y)), x != y) << x << " behind " << y;
      EXPECT_EQ(closed.hasTriplet(t(y, "in front of", x)), x != y);
    }
  EXPECT_EQ(closed.triplets.size(), 24u);  // 12 behind + 12 in front of
  // Asserted triplets are kept, first and in order.
  for (size_t i = 0; i < scene.triplets.size(); ++i) EXPECT_EQ(closed.triplets[i], scene.triplets[i]);
}

TEST_F(TeresaScene, ClosureEmitsOnlyVocabularyPredicates) {
  // A vocabulary without `below`: on top of gives nothing to add.
  Reasoner narrow(*onto, SceneBinding::bind(*onto, classes, Vocabulary({"on top of"})));
  SceneGraph g;
  g.objects = {{*classes.find("cup"), {}}, {*classes.find("table"), {}}};
  g.triplets = {{0, 0, 1}};
  EXPECT_EQ(narrow.closure(g).triplets.size(), 1u);
}

TEST(Reasoner, SubpropertyAndChainsThroughPredicatesOutsideTheVocabulary) {
  auto onto = test::turtleOntology(
      ":near a owl:ObjectProperty . :touching a owl:ObjectProperty ; rdfs:subPropertyOf :close .\n"
      ":close a owl:ObjectProperty ; owl:inverseOf :closeTo . :closeTo a owl:ObjectProperty ; rdfs:subPropertyOf :near .\n"
      ":loves a owl:ObjectProperty, owl:ReflexiveProperty, owl:SymmetricProperty .\n"
      ":Thing3 a owl:Class .\n");
  ASSERT_TRUE(onto) << onto.error().what();
  // `close` is not in the vocabulary: touching(a,b) -> close(a,b) -> closeTo(b,a) -> near(b,a).
  Reasoner r(*onto, SceneBinding::bind(*onto, Vocabulary({"thing3"}), Vocabulary({"touching", "near", "closeTo", "loves"})));
  SceneGraph g;
  g.objects = {{0, {}}, {0, {}}};
  g.triplets = {{0, 0, 1}};
  std::vector<Implication> why;
  const SceneGraph closed = r.closure(g, {}, &why);
  EXPECT_TRUE(closed.hasTriplet({1, 2, 0}));
  EXPECT_TRUE(closed.hasTriplet({1, 1, 0}));
  EXPECT_EQ(closed.triplets.size(), 3u);
  // Reflexive loops only on request, never for other predicates.
  g.triplets = {{0, 3, 1}};
  EXPECT_EQ(r.closure(g).triplets.size(), 2u);
}

TEST(Reasoner, ReflexiveLoopsOnlyWhenAsked) {
  auto onto = test::turtleOntology(":same a owl:ObjectProperty, owl:ReflexiveProperty, owl:SymmetricProperty, owl:TransitiveProperty .\n");
  ASSERT_TRUE(onto);
  Reasoner r(*onto, SceneBinding::bind(*onto, Vocabulary({"x"}), Vocabulary({"same"})));
  SceneGraph g;
  g.objects = {{0, {}}, {0, {}}};
  g.triplets = {{0, 0, 1}};
  EXPECT_EQ(r.closure(g).triplets.size(), 2u);
  ClosureOptions loops;
  loops.reflexiveLoops = true;
  const SceneGraph withLoops = r.closure(g, loops);
  EXPECT_TRUE(withLoops.hasTriplet({0, 0, 0}));
  EXPECT_TRUE(withLoops.hasTriplet({1, 0, 1}));
}

TEST_F(TeresaScene, CleanSceneHasNoViolations) {
  const int person = object("person"), chair = object("chair"), table = object("table"), cup = object("cup");
  add(person, "sitting on", chair);
  add(person, "sitting at", table);
  add(person, "holding", cup);
  add(chair, "next to", table);
  EXPECT_TRUE(violations().empty()) << violations().front().explanation;
}

TEST_F(TeresaScene, DomainViolation) {
  const int cup = object("cup"), chair = object("chair");
  add(cup, "sitting on", chair);
  auto v = ofKind(Violation::Kind::Domain);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].axiom, "domain of sitting on");
  EXPECT_EQ(v[0].objects, (std::vector<int>{cup, chair}));
  EXPECT_EQ(v[0].explanation, "cup 1 sitting on chair 1: the domain of sitting on is person; cup 1 is a grabbable object > cup");
  EXPECT_TRUE(ofKind(Violation::Kind::Range).empty());
}

TEST_F(TeresaScene, RangeViolationNamesTheDerivedAxiom) {
  const int table = object("table"), person = object("person");
  add(table, "below", person);
  auto v = ofKind(Violation::Kind::Range);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_THAT(v[0].explanation, HasSubstr("the range of below is appliance or grabbable object"));
  EXPECT_THAT(v[0].explanation, HasSubstr("person 1 is a person"));
}

TEST_F(TeresaScene, FunctionalViolation) {
  const int person = object("person"), chair1 = object("chair"), chair2 = object("chair");
  add(person, "sitting on", chair1);
  add(person, "sitting on", chair2);
  auto v = ofKind(Violation::Kind::Functional);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].axiom, "sitting on is functional");
  EXPECT_EQ(v[0].explanation,
            "person 1 sitting on 2 objects (chair 1, chair 2), but sitting on is functional: a subject has at most one");
}

TEST_F(TeresaScene, InverseFunctionalViolation) {
  const int p1 = object("person"), p2 = object("person"), chair = object("chair");
  add(p1, "sitting on", chair);
  add(p2, "sitting on", chair);
  auto v = ofKind(Violation::Kind::InverseFunctional);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_THAT(v[0].explanation, HasSubstr("person 1, person 2 all sitting on chair 1"));
}

TEST_F(TeresaScene, ConflictFoundThroughAnInverseIsReportedOnce) {
  const int cup = object("cup"), t1 = object("table"), t2 = object("table");
  add(cup, "on top of", t1);
  add(t2, "below", cup);  // implies cup on top of table 2: functional conflict, and the same for below
  auto v = violations();
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, Violation::Kind::Functional);
  EXPECT_THAT(v[0].explanation, HasSubstr("cup 1 on top of 2 objects (table 1, table 2)"));
  bool sawImplied = false;
  for (const Fact& f : v[0].facts) sawImplied |= !f.asserted;
  EXPECT_TRUE(sawImplied);
}

TEST(Reasoner, AsymmetricIrreflexiveAndTransitiveCycles) {
  auto onto = test::turtleOntology(
      ":O a owl:Class .\n"
      ":partOf a owl:ObjectProperty, owl:AsymmetricProperty, owl:TransitiveProperty .\n"
      ":near a owl:ObjectProperty, owl:IrreflexiveProperty .\n");
  ASSERT_TRUE(onto);
  Reasoner r(*onto, SceneBinding::bind(*onto, Vocabulary({"o"}), Vocabulary({"partOf", "near"})));
  SceneGraph g;
  g.objects = {{0, {}}, {0, {}}, {0, {}}};
  g.triplets = {{0, 0, 1}, {1, 0, 0}};
  auto v = r.violations(g);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, Violation::Kind::Asymmetric);
  EXPECT_EQ(v[0].explanation, "o 1 partOf o 2 and o 2 partOf o 1, but partOf is asymmetric");

  g.triplets = {{2, 1, 2}};
  v = r.violations(g);
  ASSERT_EQ(v.size(), 1u);
  EXPECT_EQ(v[0].kind, Violation::Kind::Irreflexive);
  EXPECT_THAT(v[0].explanation, HasSubstr("o 3 near o 3, but near is irreflexive"));

  // A transitive cycle of an asymmetric predicate: caught through the closure.
  g.triplets = {{0, 0, 1}, {1, 0, 2}, {2, 0, 0}};
  v = r.violations(g);
  ASSERT_FALSE(v.empty());
  EXPECT_EQ(v[0].kind, Violation::Kind::Asymmetric);
  EXPECT_THAT(v[0].explanation, HasSubstr("(implied)"));
}

TEST(Reasoner, DisjointTypingAndUnknownNames) {
  auto onto = test::turtleOntology(
      ":Person a owl:Class . :Furniture a owl:Class . :Person owl:disjointWith :Furniture .\n"
      ":Cyborg a owl:Class ; rdfs:subClassOf :Person, :Furniture .\n"
      ":near a owl:ObjectProperty .\n");
  ASSERT_TRUE(onto);
  Reasoner r(*onto, SceneBinding::bind(*onto, Vocabulary({"cyborg", "person", "unicorn"}), Vocabulary({"near", "flies over"})));
  EXPECT_EQ(r.binding().problems.size(), 2u);
  SceneGraph g;
  g.objects = {{0, {}}, {1, {}}, {2, {}}};
  g.triplets = {{1, 1, 0}, {1, 0, 2}};
  auto v = r.violations(g);
  std::vector<Violation::Kind> kinds;
  for (auto& x : v) kinds.push_back(x.kind);
  EXPECT_EQ(kinds, (std::vector<Violation::Kind>{Violation::Kind::DisjointTyping, Violation::Kind::UnknownClass,
                                                 Violation::Kind::UnknownPredicate}));
  EXPECT_EQ(v[0].explanation, "cyborg 1 is a Cyborg, which is both a Furniture and a Person, but those classes are disjoint");
  EXPECT_EQ(v[1].explanation, "unicorn 1: the class \"unicorn\" is not in the ontology");
  EXPECT_EQ(v[2].explanation, "person 1 flies over cyborg 1: the predicate \"flies over\" is not in the ontology");
}

}  // namespace
}  // namespace ogsgg
