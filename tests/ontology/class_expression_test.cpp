// Hand-made cases for each domain/range expression kind, nesting, and the derived axioms.

#include <gtest/gtest.h>

#include "core/ontology/constraint_tensor.h"
#include "tests/ontology/turtle_fixture.h"

namespace ogsgg {
namespace {

using test::classIndex;
using test::propertyIndex;
using test::turtleOntology;

// Four leaf classes under two roots: A1, A2 under A; B1, B2 under B.
const std::string kClasses =
    ":A a owl:Class . :B a owl:Class .\n"
    ":A1 a owl:Class ; rdfs:subClassOf :A . :A2 a owl:Class ; rdfs:subClassOf :A .\n"
    ":B1 a owl:Class ; rdfs:subClassOf :B . :B2 a owl:Class ; rdfs:subClassOf :B .\n";

std::string domainsOf(const std::string& axioms) {
  auto onto = turtleOntology(kClasses + ":p a owl:ObjectProperty .\n" + axioms);
  EXPECT_TRUE(onto) << onto.error().what();
  if (!onto) return "";
  const int p = propertyIndex(*onto, "p");
  std::string out;
  for (const char* c : {"A", "A1", "A2", "B", "B1", "B2"})
    if (onto->satisfiesAll(classIndex(*onto, c), onto->property(p).domains)) out += std::string(out.empty() ? "" : " ") + c;
  return out;
}

TEST(ClassExpression, NamedClassIncludesSubclasses) { EXPECT_EQ(domainsOf(":p rdfs:domain :A ."), "A A1 A2"); }

TEST(ClassExpression, Union) { EXPECT_EQ(domainsOf(":p rdfs:domain [ owl:unionOf ( :A1 :B ) ] ."), "A1 B B1 B2"); }

TEST(ClassExpression, Intersection) {
  EXPECT_EQ(domainsOf(":p rdfs:domain [ owl:intersectionOf ( :A [ owl:complementOf :A2 ] ) ] ."), "A A1");
}

TEST(ClassExpression, Complement) { EXPECT_EQ(domainsOf(":p rdfs:domain [ owl:complementOf :B1 ] ."), "A A1 A2 B B2"); }

TEST(ClassExpression, ComplementOfUnion) {
  EXPECT_EQ(domainsOf(":p rdfs:domain [ owl:complementOf [ owl:unionOf ( :A :B1 ) ] ] ."), "B B2");
}

TEST(ClassExpression, EmptyUnionIsNothing) { EXPECT_EQ(domainsOf(":p rdfs:domain [ owl:unionOf () ] ."), ""); }

TEST(ClassExpression, ThingAndNothing) {
  EXPECT_EQ(domainsOf(":p rdfs:domain owl:Thing ."), "A A1 A2 B B1 B2");
  EXPECT_EQ(domainsOf(":p rdfs:domain owl:Nothing ."), "");
}

TEST(ClassExpression, DeepNesting) {
  // not (not (A1 or (B and not B2)))  ==  A1 or B1 (and B itself: B is not B2)
  EXPECT_EQ(domainsOf(":p rdfs:domain [ owl:complementOf [ owl:complementOf [ owl:unionOf ( :A1 "
                      "[ owl:intersectionOf ( :B [ owl:complementOf :B2 ] ) ] ) ] ] ] ."),
            "A1 B B1");
}

TEST(ClassExpression, SeveralDomainAxiomsIntersect) {
  EXPECT_EQ(domainsOf(":p rdfs:domain [ owl:unionOf ( :A1 :B1 ) ] .\n:p rdfs:domain :A ."), "A1");
}

TEST(ClassExpression, UnsupportedAxiomIsNoRestrictionAndReported) {
  auto onto = turtleOntology(kClasses + ":q a owl:ObjectProperty .\n:p a owl:ObjectProperty ;\n"
                                        "  rdfs:domain [ a owl:Restriction ; owl:onProperty :q ; owl:someValuesFrom :B ] ;\n"
                                        "  rdfs:domain :A ;\n"
                                        "  rdfs:range [ owl:oneOf ( :x :y ) ] .\n");
  ASSERT_TRUE(onto) << onto.error().what();
  const ObjectProperty& p = onto->property(propertyIndex(*onto, "p"));
  EXPECT_EQ(p.domains.size(), 1u);  // only :A remains
  EXPECT_TRUE(p.ranges.empty());
  int unsupported = 0;
  for (const OntologyNote& n : onto->report()) {
    if (n.kind != OntologyNote::Kind::Unsupported) continue;
    ++unsupported;
    EXPECT_EQ(n.entity, "p");
    EXPECT_NE(n.message.find("treated as no restriction"), std::string::npos) << n.message;
  }
  EXPECT_EQ(unsupported, 2);
}

TEST(ClassExpression, DatatypeRangeIsUnsupported) {
  auto onto = turtleOntology(kClasses + ":p a owl:ObjectProperty ; rdfs:range xsd:string .\n");
  ASSERT_TRUE(onto);
  ASSERT_EQ(onto->report().size(), 1u);
  EXPECT_NE(onto->report()[0].message.find("datatype"), std::string::npos);
}

TEST(DerivedAxioms, InverseGivesDomainAndRangeBothWays) {
  for (const char* decl : {":p owl:inverseOf :q .", ":q owl:inverseOf :p ."}) {
    auto onto = turtleOntology(kClasses + ":p a owl:ObjectProperty ; rdfs:domain :A ; rdfs:range :B .\n:q a owl:ObjectProperty .\n" + decl);
    ASSERT_TRUE(onto);
    const ObjectProperty& q = onto->property(propertyIndex(*onto, "q"));
    ASSERT_EQ(q.domains.size(), 1u) << decl;
    ASSERT_EQ(q.ranges.size(), 1u);
    EXPECT_TRUE(onto->satisfiesAll(classIndex(*onto, "B1"), q.domains));
    EXPECT_FALSE(onto->satisfiesAll(classIndex(*onto, "A1"), q.domains));
    EXPECT_TRUE(onto->satisfiesAll(classIndex(*onto, "A2"), q.ranges));
    EXPECT_EQ(q.domains[0].via, "inverse of p");
    EXPECT_TRUE(q.domains[0].fromRange);
  }
}

TEST(DerivedAxioms, SubpropertyInheritsTransitively) {
  auto onto = turtleOntology(kClasses +
                             ":top a owl:ObjectProperty ; rdfs:domain :A .\n"
                             ":mid a owl:ObjectProperty ; rdfs:subPropertyOf :top ; rdfs:range :B .\n"
                             ":low a owl:ObjectProperty ; rdfs:subPropertyOf :mid ; rdfs:domain [ owl:unionOf ( :A1 :B1 ) ] .\n"
                             ":free a owl:ObjectProperty ; rdfs:subPropertyOf owl:topObjectProperty .\n");
  ASSERT_TRUE(onto);
  const ObjectProperty& low = onto->property(propertyIndex(*onto, "low"));
  EXPECT_EQ(low.domains.size(), 2u);
  EXPECT_EQ(low.ranges.size(), 1u);
  EXPECT_TRUE(onto->satisfiesAll(classIndex(*onto, "A1"), low.domains));
  EXPECT_FALSE(onto->satisfiesAll(classIndex(*onto, "B1"), low.domains));  // top's domain is A
  EXPECT_TRUE(onto->property(propertyIndex(*onto, "free")).domains.empty());
  EXPECT_TRUE(onto->property(propertyIndex(*onto, "free")).superProperties.empty());
}

TEST(DerivedAxioms, InverseOfASubproperty) {
  // low ⊑ top, top has domain A; lowInv inverseOf low: lowInv's range must be A.
  auto onto = turtleOntology(kClasses +
                             ":top a owl:ObjectProperty ; rdfs:domain :A .\n"
                             ":low a owl:ObjectProperty ; rdfs:subPropertyOf :top .\n"
                             ":lowInv a owl:ObjectProperty ; owl:inverseOf :low .\n");
  ASSERT_TRUE(onto);
  const ObjectProperty& inv = onto->property(propertyIndex(*onto, "lowInv"));
  ASSERT_EQ(inv.ranges.size(), 1u);
  EXPECT_FALSE(onto->satisfiesAll(classIndex(*onto, "B"), inv.ranges));
  EXPECT_EQ(inv.ranges[0].via, "subproperty of top, inverse of low");
}

TEST(DerivedAxioms, SymmetricPropertyConstrainsBothEnds) {
  auto onto = turtleOntology(kClasses + ":p a owl:ObjectProperty, owl:SymmetricProperty ; rdfs:domain :A .\n");
  ASSERT_TRUE(onto);
  const ObjectProperty& p = onto->property(propertyIndex(*onto, "p"));
  EXPECT_FALSE(onto->satisfiesAll(classIndex(*onto, "B"), p.ranges));
  EXPECT_TRUE(onto->satisfiesAll(classIndex(*onto, "A2"), p.ranges));
}

TEST(Hierarchy, EquivalenceCyclesAndDefinedClasses) {
  auto onto = turtleOntology(
      ":X a owl:Class ; owl:equivalentClass :Y . :Y a owl:Class . :Z a owl:Class ; rdfs:subClassOf :Y .\n"
      ":C1 a owl:Class ; rdfs:subClassOf :C2 . :C2 a owl:Class ; rdfs:subClassOf :C1 .\n"
      ":D a owl:Class ; owl:equivalentClass [ owl:intersectionOf ( :X [ owl:complementOf :Z ] ) ] .\n"
      ":U a owl:Class ; owl:equivalentClass [ owl:unionOf ( :U1 :U2 ) ] . :U1 a owl:Class . :U2 a owl:Class .\n");
  ASSERT_TRUE(onto) << onto.error().what();
  EXPECT_TRUE(onto->isSubClassOf(classIndex(*onto, "Y"), classIndex(*onto, "X")));
  EXPECT_TRUE(onto->isSubClassOf(classIndex(*onto, "Z"), classIndex(*onto, "X")));
  EXPECT_TRUE(onto->isSubClassOf(classIndex(*onto, "C1"), classIndex(*onto, "C2")));
  EXPECT_TRUE(onto->isSubClassOf(classIndex(*onto, "C2"), classIndex(*onto, "C1")));
  EXPECT_TRUE(onto->isSubClassOf(classIndex(*onto, "D"), classIndex(*onto, "X")));
  EXPECT_TRUE(onto->isSubClassOf(classIndex(*onto, "U1"), classIndex(*onto, "U")));
  EXPECT_FALSE(onto->isSubClassOf(classIndex(*onto, "U"), classIndex(*onto, "U1")));
}

TEST(Hierarchy, DisjointnessForms) {
  auto onto = turtleOntology(
      ":A a owl:Class . :B a owl:Class . :C a owl:Class . :A1 a owl:Class ; rdfs:subClassOf :A .\n"
      ":A owl:disjointWith :B .\n"
      "[] a owl:AllDisjointClasses ; owl:members ( :B :C ) .\n"
      ":W a owl:Class ; owl:disjointUnionOf ( :W1 :W2 ) . :W1 a owl:Class . :W2 a owl:Class .\n");
  ASSERT_TRUE(onto);
  EXPECT_TRUE(onto->areDisjoint(classIndex(*onto, "A1"), classIndex(*onto, "B")));
  EXPECT_TRUE(onto->areDisjoint(classIndex(*onto, "C"), classIndex(*onto, "B")));
  EXPECT_FALSE(onto->areDisjoint(classIndex(*onto, "A"), classIndex(*onto, "C")));
  EXPECT_TRUE(onto->areDisjoint(classIndex(*onto, "W1"), classIndex(*onto, "W2")));
  EXPECT_TRUE(onto->isSubClassOf(classIndex(*onto, "W2"), classIndex(*onto, "W")));
}

TEST(Labels, MatchingRules) {
  auto onto = turtleOntology(
      ":WalkingFrame a owl:Class .\n"                                     // no label: the IRI fragment
      ":Tv a owl:Class ; rdfs:label \"television\"@en, \"televisor\"@es .\n"
      ":Sofa a owl:Class ; rdfs:label \"couch\" .\n"
      ":onTopOf a owl:ObjectProperty ; rdfs:label \"on top of\" .\n");
  ASSERT_TRUE(onto);
  for (const char* name : {"walking frame", "WalkingFrame", "walking_frame", "WALKINGFRAME", "walkingframe"})
    EXPECT_TRUE(onto->matchClass(name).ok()) << name;
  EXPECT_EQ(onto->cls(classIndex(*onto, "televisor")).label, "television");  // English preferred for display
  EXPECT_TRUE(onto->matchClass("Televisor").ok());                          // any language matches
  EXPECT_TRUE(onto->matchClass("couch").ok());
  EXPECT_TRUE(onto->matchClass("Sofa").ok());  // no label matches "sofa": the IRI fragment is the fallback
  EXPECT_FALSE(onto->matchClass("chair").ok());
  EXPECT_TRUE(onto->matchClass("chair").candidates.empty());
  EXPECT_TRUE(onto->matchProperty("on_top_of").ok());
  EXPECT_TRUE(onto->matchProperty("OnTopOf").ok());
  EXPECT_FALSE(onto->matchProperty("on top").ok());
}

}  // namespace
}  // namespace ogsgg
