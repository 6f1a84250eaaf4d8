// The class restrictions and property chains at work (DESIGN.md "Class-local restrictions and property chains"):
// a hand-written ontology with one case per rule, and the cells, closures, violations and culls computed by
// hand for it. Every expectation below is read off the ontology text, not off a run.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/eval/post_processor.h"
#include "core/ontology/constraint_tensor.h"
#include "core/ontology/reasoner.h"
#include "tests/ontology/turtle_fixture.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

// hasHandle ⊑ hasPart; partOf = hasPart⁻; under = on⁻; near symmetric. No domain or range anywhere, so every
// cell the paper's tensor has is true, and each false cell below is a restriction's doing.
const char* kHouse = R"(
:hasPart a owl:ObjectProperty .
:hasHandle a owl:ObjectProperty ; rdfs:subPropertyOf :hasPart .
:partOf a owl:ObjectProperty ; owl:inverseOf :hasPart .
:on a owl:ObjectProperty .
:under a owl:ObjectProperty ; owl:inverseOf :on .
:contains a owl:ObjectProperty .
:sittingOn a owl:ObjectProperty .
:near a owl:ObjectProperty , owl:SymmetricProperty .
:locatedIn a owl:ObjectProperty ; owl:propertyChainAxiom ( :on :locatedIn ) .
:stackedOn a owl:ObjectProperty ; owl:propertyChainAxiom ( :on :on :on ) .
:ownedBy a owl:ObjectProperty ; owl:propertyChainAxiom ( [ owl:inverseOf :hasPart ] :ownedBy ) .
:heldBy a owl:ObjectProperty ; owl:propertyChainAxiom ( [ owl:inverseOf :contains ] :heldBy ) .
:closeTo a owl:ObjectProperty ; owl:propertyChainAxiom ( [ owl:inverseOf :near ] :near ) .
:handle a owl:Class .
:knob a owl:Class .
:seat a owl:Class .
:leg a owl:Class .
:food a owl:Class .
:apple a owl:Class ; rdfs:subClassOf :food .
:cup a owl:Class ;
  rdfs:subClassOf [ a owl:Restriction ; owl:onProperty :contains ; owl:maxQualifiedCardinality "0"^^xsd:nonNegativeInteger ; owl:onClass :person ] .
:person a owl:Class ;
  rdfs:subClassOf [ a owl:Restriction ; owl:onProperty :contains ; owl:maxCardinality "0"^^xsd:nonNegativeInteger ] ,
                  [ a owl:Restriction ; owl:onProperty :sittingOn ; owl:maxCardinality "1"^^xsd:nonNegativeInteger ] .
:room a owl:Class .
:container a owl:Class .
:drawer a owl:Class ; rdfs:subClassOf :container ,
  [ a owl:Restriction ; owl:onProperty :hasPart ; owl:allValuesFrom :handle ] .
:smallDrawer a owl:Class ; rdfs:subClassOf :drawer .
:plate a owl:Class ;
  rdfs:subClassOf [ a owl:Restriction ; owl:onProperty [ owl:inverseOf :on ] ; owl:allValuesFrom :food ] .
:box a owl:Class ;
  owl:equivalentClass [ a owl:Class ; owl:intersectionOf ( :container
      [ a owl:Restriction ; owl:onProperty :contains ; owl:allValuesFrom :cup ] ) ] .
:chair a owl:Class ;
  rdfs:subClassOf [ a owl:Restriction ; owl:onProperty :hasPart ; owl:maxQualifiedCardinality "1"^^xsd:nonNegativeInteger ; owl:onClass :seat ] ,
                  [ a owl:Restriction ; owl:onProperty :hasPart ; owl:allValuesFrom [ owl:oneOf ( :seat1 :seat2 ) ] ] ,
                  [ a owl:Restriction ; owl:onProperty :hasPart ; owl:someValuesFrom :leg ] .
)";

class RestrictionSemantics : public ::testing::Test {
 protected:
  void SetUp() override {
    auto r = test::turtleOntology(kHouse);
    ASSERT_TRUE(r) << r.error().what();
    onto.emplace(std::move(r).value());
    std::vector<int> all(static_cast<size_t>(onto->classCount()));
    for (int i = 0; i < onto->classCount(); ++i) all[static_cast<size_t>(i)] = i;
    tensor.emplace(ConstraintTensor::build(*onto, all, Semantics::Restrictions));
    paper.emplace(ConstraintTensor::build(*onto, all, Semantics::Paper));
    std::vector<std::string> classNames, predicateNames;
    for (const OntologyClass& c : onto->classes()) classNames.push_back(c.label);
    for (const ObjectProperty& p : onto->properties()) predicateNames.push_back(p.label);
    classes = Vocabulary(classNames);
    predicates = Vocabulary(predicateNames);
  }
  int c(const char* name) const { return test::classIndex(*onto, name); }
  int p(const char* name) const { return test::propertyIndex(*onto, name); }
  bool C(const char* s, const char* o, const char* q) const { return tensor->allowed(c(s), c(o), p(q)); }
  int object(SceneGraph& g, const char* cls) const {
    g.objects.push_back({*classes.find(cls), {0, 0, 10, 10}});
    return static_cast<int>(g.objects.size()) - 1;
  }
  Triplet t(int s, const char* q, int o) const { return {s, *predicates.find(q), o}; }
  Reasoner reasoner(Semantics semantics = Semantics::Restrictions) const {
    return Reasoner(*onto, SceneBinding::bind(*onto, classes, predicates), semantics);
  }
  std::vector<Violation> ofKind(const SceneGraph& g, Violation::Kind kind, Semantics semantics = Semantics::Restrictions) const {
    std::vector<Violation> out;
    for (Violation& v : reasoner(semantics).violations(g))
      if (v.kind == kind) out.push_back(v);
    return out;
  }
  std::optional<Ontology> onto;
  std::optional<ConstraintTensor> tensor, paper;
  Vocabulary classes, predicates;
};

TEST_F(RestrictionSemantics, AllValuesFromDirectInheritedAndThroughASubProperty) {
  EXPECT_FALSE(C("drawer", "knob", "hasPart"));      // drawer ⊑ ∀ hasPart.handle
  EXPECT_TRUE(C("drawer", "handle", "hasPart"));
  EXPECT_FALSE(C("smallDrawer", "knob", "hasPart"));  // inherited
  EXPECT_FALSE(C("drawer", "knob", "hasHandle"));     // hasHandle ⊑ hasPart
  EXPECT_TRUE(C("drawer", "handle", "hasHandle"));
  EXPECT_TRUE(C("knob", "drawer", "hasPart"));        // a knob is not restricted
  EXPECT_TRUE(C("drawer", "knob", "on"));             // another property
  EXPECT_TRUE(paper->allowed(c("drawer"), c("knob"), p("hasPart")));  // the paper's tensor knows nothing of it
}

TEST_F(RestrictionSemantics, AllValuesFromThroughANamedInverseAndAnInverseExpression) {
  // partOf = hasPart⁻: knob partOf drawer is drawer hasPart knob.
  EXPECT_FALSE(C("knob", "drawer", "partOf"));
  EXPECT_TRUE(C("handle", "drawer", "partOf"));
  // plate ⊑ ∀ on⁻.food: whatever is on a plate is food; said with under, the plate is the subject.
  EXPECT_FALSE(C("cup", "plate", "on"));
  EXPECT_TRUE(C("apple", "plate", "on"));
  EXPECT_FALSE(C("plate", "cup", "under"));
  EXPECT_TRUE(C("plate", "apple", "under"));
  EXPECT_TRUE(C("plate", "cup", "on"));  // the plate on a cup: not restricted
}

TEST_F(RestrictionSemantics, AConjunctOfAnEquivalentClassIntersection) {
  EXPECT_TRUE(onto->isSubClassOf(c("box"), c("container")));
  EXPECT_FALSE(C("box", "apple", "contains"));  // box ≡ container ⊓ ∀ contains.cup
  EXPECT_TRUE(C("box", "cup", "contains"));
  EXPECT_TRUE(C("container", "apple", "contains"));  // the ⊑ direction only: a container need not be a box
}

TEST_F(RestrictionSemantics, AtMostZeroQualifiedAndNot) {
  EXPECT_FALSE(C("person", "cup", "contains"));  // person ⊑ ≤ 0 contains
  EXPECT_FALSE(C("person", "person", "contains"));
  EXPECT_FALSE(C("cup", "person", "contains"));  // cup ⊑ ≤ 0 contains.person
  EXPECT_TRUE(C("cup", "apple", "contains"));
  EXPECT_TRUE(C("cup", "person", "on"));
}

TEST_F(RestrictionSemantics, CountsAndWhyACellWasCleared) {
  const int P = onto->propertyCount(), n = onto->classCount();
  EXPECT_EQ(paper->countAllowed(), static_cast<uint64_t>(n) * n * P);  // no domain or range at all
  uint64_t cleared = 0;
  for (int s = 0; s < n; ++s)
    for (int o = 0; o < n; ++o)
      for (int q = 0; q < P; ++q) cleared += !tensor->allowed(s, o, q);
  EXPECT_EQ(tensor->countCleared(), cleared);
  EXPECT_EQ(tensor->countAllowed(), paper->countAllowed() - cleared);
  // By hand: drawer and smallDrawer × 20 non-handle objects × {hasPart, hasHandle}, and the same partOf cells
  // (80); plate: 19 non-food subjects of on, and of under as objects (38); box: 19 non-cup objects of contains;
  // person: every object of contains (21), cup: person (1).
  std::vector<std::string> names;
  for (const OntologyClass& k : onto->classes()) names.push_back(k.label);
  const int nonHandle = n - 1, nonFood = n - 2, nonCup = n - 1;
  EXPECT_EQ(cleared, static_cast<uint64_t>(2 * nonHandle * 3 + 2 * nonFood + nonCup + n + 1)) << "classes: " << n;
  const std::vector<int> why = tensor->clearedBy(c("knob"), c("drawer"), p("partOf"));
  ASSERT_EQ(why.size(), 1u);
  EXPECT_THAT(onto->describe(onto->restrictionRules()[static_cast<size_t>(why[0])]), HasSubstr("\u2200 hasPart.handle on drawer (case.ttl:"));
  EXPECT_TRUE(tensor->clearedBy(c("handle"), c("drawer"), p("partOf")).empty());
}

TEST_F(RestrictionSemantics, UnsupportedFillersAndExpectedRelationsNeverPrune) {
  // chair ⊑ ∀ hasPart.{seat1, seat2}: an enumeration of individuals cannot be read, so it is reported and not used.
  bool reported = false;
  for (const OntologyNote& note : onto->report())
    reported = reported || (note.entity == "chair" && note.kind == OntologyNote::Kind::Unsupported && note.message.find("owl:oneOf") != std::string::npos);
  EXPECT_TRUE(reported);
  EXPECT_TRUE(C("chair", "knob", "hasPart"));
  // ∃ hasPart.leg is kept as an expected relation.
  int expected = 0;
  for (const auto& [from, r] : onto->restrictionsOf(c("chair"))) expected += isExpectedRelation(*r);
  EXPECT_EQ(expected, 1);
}

TEST_F(RestrictionSemantics, ViolationsOfAllValuesAndAtMostZero) {
  SceneGraph g;
  const int drawer = object(g, "drawer"), knob = object(g, "knob"), handle = object(g, "handle"), person = object(g, "person"),
            cup = object(g, "cup");
  g.triplets = {t(knob, "partOf", drawer), t(handle, "partOf", drawer), t(person, "contains", cup)};
  const auto found = ofKind(g, Violation::Kind::Restriction);
  ASSERT_EQ(found.size(), 2u);
  EXPECT_THAT(found[0].explanation, HasSubstr("knob 1 partOf drawer 1: drawer says \u2200 hasPart.handle; knob 1 is a knob"));
  EXPECT_THAT(found[1].explanation, HasSubstr("person 1 contains cup 1: person says \u2264 0 contains"));
  EXPECT_TRUE(ofKind(g, Violation::Kind::Restriction, Semantics::Paper).empty());
}

// ≤ 0 contains on person: nothing may be contained, an object of a class the ontology does not know either (found by
// fuzzing: the explanation looked that class up).
TEST_F(RestrictionSemantics, AtMostZeroWithAnObjectOfAnUnknownClass) {
  SceneGraph g;
  const int person = object(g, "person");
  classes.add("spaceship");
  const int unknown = object(g, "spaceship");
  g.triplets = {t(person, "contains", unknown)};
  const auto found = ofKind(g, Violation::Kind::Restriction);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_THAT(found[0].explanation, HasSubstr("person says \u2264 0 contains; spaceship 1 is of a class the ontology does not know"));
}

TEST_F(RestrictionSemantics, AtMostOneIsAClassLocalFunctionalPredicate) {
  SceneGraph g;
  const int person = object(g, "person"), chair = object(g, "chair"), chair2 = object(g, "chair"), seat = object(g, "seat"),
            seat2 = object(g, "seat"), leg = object(g, "leg");
  g.triplets = {t(person, "sittingOn", chair), t(person, "sittingOn", chair2), t(chair, "hasPart", seat), t(chair, "hasPart", leg)};
  auto found = ofKind(g, Violation::Kind::AtMostOne);
  ASSERT_EQ(found.size(), 1u);  // a seat and a leg are one seat: qualified ≤ 1 counts seats only
  EXPECT_EQ(found[0].objects, (std::vector<int>{person, chair, chair2}));
  EXPECT_THAT(found[0].explanation, HasSubstr("person 1 has 2 (chair 1, chair 2) where person says \u2264 1 sittingOn"));
  g.triplets.push_back(t(seat2, "partOf", chair));  // the second seat, said the other way round
  found = ofKind(g, Violation::Kind::AtMostOne);
  ASSERT_EQ(found.size(), 2u);
  const Violation& seats = found[0].objects.front() == chair ? found[0] : found[1];
  EXPECT_EQ(seats.objects, (std::vector<int>{chair, seat, seat2}));
  EXPECT_THAT(seats.explanation, HasSubstr("chair 1 has 2 (seat 1, seat 2) where chair says \u2264 1 hasPart.seat"));
  EXPECT_TRUE(ofKind(g, Violation::Kind::AtMostOne, Semantics::Paper).empty());
}

TEST_F(RestrictionSemantics, TheAxiomsLevelCullsASecondObject) {
  SceneGraph g;
  const int person = object(g, "person"), chair = object(g, "chair"), chair2 = object(g, "chair");
  const int P = predicates.size();
  ScoreTable scores(3, P);
  for (float& v : scores.data()) v = std::numeric_limits<float>::quiet_NaN();
  const int sitting = *predicates.find("sittingOn");
  scores.at(ScoreTable::rowOf(person, chair, 3), sitting) = 0.9f;
  scores.at(ScoreTable::rowOf(person, chair2, 3), sitting) = 0.8f;
  const SceneBinding b = SceneBinding::bind(*onto, classes, predicates);
  for (Semantics semantics : {Semantics::Restrictions, Semantics::Paper}) {
    const PostProcessor post(*onto, {b.predicates, b.classes, b.predicateOf}, PostLevel::Axioms, ImpliedTriplets::Free, semantics);
    PostResult r;
    post.run(g, scores, 1, 0, r, true);
    if (semantics == Semantics::Restrictions) {
      ASSERT_EQ(r.ranked.size(), 1u);
      EXPECT_EQ(r.ranked[0].o, chair);
      ASSERT_EQ(r.pruned.size(), 1u);
      EXPECT_EQ(r.pruned[0].o, chair2);
      EXPECT_THAT(r.pruned[0].axiom, HasSubstr("at most one: \u2264 1 sittingOn on person"));
    } else {
      EXPECT_EQ(r.ranked.size(), 2u);
    }
  }
}

TEST_F(RestrictionSemantics, TheConstraintsLevelPrunesWhatARestrictionCleared) {
  SceneGraph g;
  const int drawer = object(g, "drawer"), knob = object(g, "knob");
  ScoreTable scores(2, predicates.size());
  for (float& v : scores.data()) v = 0.1f;
  const SceneBinding b = SceneBinding::bind(*onto, classes, predicates);
  const PostProcessor post(*onto, {b.predicates, b.classes, b.predicateOf}, PostLevel::Constraints);
  PostResult r;
  post.run(g, scores, predicates.size(), 0, r, true);
  bool pruned = false;
  for (const PrunedTriplet& x : r.pruned)
    if (x.s == drawer && x.o == knob && x.p == *predicates.find("hasPart"))
      pruned = x.axiom.find("the class restriction \u2200 hasPart.handle on drawer") != std::string::npos;
  EXPECT_TRUE(pruned);
  EXPECT_EQ(r.ranked.size() + r.pruned.size(), static_cast<size_t>(2 * predicates.size()));
}

TEST_F(RestrictionSemantics, ChainsOfTwoAndThreeStepsAndThroughAnInverse) {
  SceneGraph g;
  const int cup = object(g, "cup"), plate = object(g, "plate"), room = object(g, "room"), box = object(g, "box"), box2 = object(g, "box"),
            drawer = object(g, "drawer"), handle = object(g, "handle"), person = object(g, "person");
  g.triplets = {t(cup, "on", plate), t(plate, "locatedIn", room),                       // on ∘ locatedIn ⊑ locatedIn
                t(plate, "on", box), t(box, "on", box2),                                  // on ∘ on ∘ on ⊑ stackedOn
                t(drawer, "hasPart", handle), t(drawer, "ownedBy", person)};              // hasPart⁻ ∘ ownedBy ⊑ ownedBy
  std::vector<Implication> why;
  const SceneGraph closed = reasoner().closure(g, {}, &why);
  EXPECT_TRUE(closed.hasTriplet(t(cup, "locatedIn", room)));
  EXPECT_TRUE(closed.hasTriplet(t(cup, "stackedOn", box2)));
  EXPECT_FALSE(closed.hasTriplet(t(plate, "stackedOn", box2)));  // two steps of on only
  EXPECT_TRUE(closed.hasTriplet(t(handle, "ownedBy", person)));
  std::map<std::string, std::string> rules;
  for (const Implication& i : why)
    if (i.kind == ImplicationRule::Chain) rules[predicates.name(i.triplet.p)] += i.rule;
  EXPECT_EQ(rules["locatedIn"], "chain on \u2218 locatedIn \u2291 locatedIn");
  EXPECT_EQ(rules["stackedOn"], "chain on \u2218 on \u2218 on \u2291 stackedOn");
  EXPECT_EQ(rules["ownedBy"], "chain partOf \u2218 ownedBy \u2291 ownedBy");
  // The paper's semantics has no chains.
  const SceneGraph plain = reasoner(Semantics::Paper).closure(g);
  EXPECT_FALSE(plain.hasTriplet(t(cup, "locatedIn", room)));
  EXPECT_TRUE(plain.hasTriplet(t(handle, "partOf", drawer)));
}

TEST_F(RestrictionSemantics, AChainThroughAnInverseWithoutANameIsReported) {
  // heldBy ⊑ contains⁻ ∘ heldBy: contains has no named inverse, so the chain is not used.
  EXPECT_TRUE(onto->property(p("heldBy")).chains.empty());
  bool reported = false;
  for (const OntologyNote& note : onto->report())
    reported = reported || (note.entity == "heldBy" && note.message.find("inverse(contains), and contains has no named inverse") != std::string::npos);
  EXPECT_TRUE(reported);
  // A symmetric property is its own inverse: closeTo ⊑ near⁻ ∘ near reads as near ∘ near.
  ASSERT_EQ(onto->property(p("closeTo")).chains.size(), 1u);
  EXPECT_EQ(onto->property(p("closeTo")).chains[0], (std::vector<int>{p("near"), p("near")}));
  EXPECT_EQ(onto->property(p("ownedBy")).chains.size(), 1u);
}

}  // namespace
}  // namespace ogsgg
