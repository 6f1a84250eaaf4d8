// Class-local restrictions (DESIGN.md "Class-local restrictions and property chains"), as read from the forms
// Protégé and rdflib write: a superclass that is an owl:Restriction, a conjunct of a superclass or
// equivalent-class intersection, on a named property or on [owl:inverseOf p], qualified or not; listed for a
// class with its superclasses' (restrictionsOf). A restriction that cannot be read is an unsupported note.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/ontology/turtle_fixture.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

const char* kRobot = R"(
:hasPart a owl:ObjectProperty .
:isOn a owl:ObjectProperty .
:colour a owl:DatatypeProperty .
:Handle a owl:Class .
:Leg a owl:Class .
:Furniture a owl:Class .
:Cup a owl:Class ;
  rdfs:subClassOf [ a owl:Restriction ; owl:onProperty :hasPart ; owl:allValuesFrom :Handle ] ,
                  [ a owl:Restriction ; owl:onProperty :hasPart ; owl:someValuesFrom :Handle ] ,
                  [ a owl:Restriction ; owl:onProperty :isOn ; owl:maxCardinality "1"^^xsd:nonNegativeInteger ] ,
                  [ a owl:Restriction ; owl:onProperty [ owl:inverseOf :isOn ] ; owl:maxCardinality "0"^^xsd:nonNegativeInteger ] .
:Mug a owl:Class ; rdfs:subClassOf :Cup .
:Table a owl:Class ;
  owl:equivalentClass [ a owl:Class ; owl:intersectionOf ( :Furniture
      [ a owl:Restriction ; owl:onProperty :hasPart ; owl:qualifiedCardinality "4"^^xsd:nonNegativeInteger ; owl:onClass :Leg ] ) ] ;
  rdfs:subClassOf [ a owl:Restriction ; owl:onProperty :hasPart ; owl:minQualifiedCardinality "2"^^xsd:nonNegativeInteger ; owl:onClass :Leg ] ,
                  [ a owl:Restriction ; owl:onProperty :isOn ; owl:hasValue :floor ] .
:Odd a owl:Class ;
  rdfs:subClassOf [ a owl:Restriction ; owl:onProperty :colour ; owl:allValuesFrom xsd:string ] ,
                  [ a owl:Restriction ; owl:onProperty :hasPart ; owl:maxCardinality "many" ] ,
                  [ a owl:Restriction ; owl:onProperty :hasPart ; owl:maxQualifiedCardinality "1"^^xsd:nonNegativeInteger ] ,
                  [ a owl:Restriction ; owl:onProperty :hasPart ; owl:allValuesFrom [ a owl:Restriction ; owl:onProperty :isOn ; owl:someValuesFrom :Leg ] ] .
)";

class ClassRestrictions : public ::testing::Test {
 protected:
  void SetUp() override {
    auto r = test::turtleOntology(kRobot);
    ASSERT_TRUE(r) << r.error().what();
    onto.emplace(std::move(r).value());
  }
  int cls(const char* name) const { return test::classIndex(*onto, name); }
  int prop(const char* name) const { return onto->matchProperty(name).index; }
  std::vector<std::string> described(int c) const {
    std::vector<std::string> out;
    for (const auto& [from, r] : onto->restrictionsOf(c)) out.push_back(onto->cls(from).label + ": " + onto->describe(*r));
    return out;
  }
  std::optional<Ontology> onto;
};

TEST_F(ClassRestrictions, EveryKindIsRead) {
  const auto& cup = onto->cls(cls("Cup")).restrictions;
  ASSERT_EQ(cup.size(), 4u);
  EXPECT_EQ(cup[0].kind, ClassRestriction::Kind::All);
  EXPECT_EQ(cup[0].property, prop("hasPart"));
  EXPECT_FALSE(cup[0].inverse);
  EXPECT_EQ(onto->describe(cup[0].filler), "Handle");
  EXPECT_EQ(cup[1].kind, ClassRestriction::Kind::Some);
  EXPECT_EQ(cup[2].kind, ClassRestriction::Kind::Max);
  EXPECT_EQ(cup[2].cardinality, 1);
  EXPECT_EQ(cup[2].filler, -1);  // unqualified
  EXPECT_EQ(cup[3].kind, ClassRestriction::Kind::Max);
  EXPECT_EQ(cup[3].cardinality, 0);
  EXPECT_TRUE(cup[3].inverse);
  EXPECT_EQ(cup[3].property, prop("isOn"));
  EXPECT_EQ(cup[0].file, "case.ttl");
  EXPECT_GT(cup[0].line, 0);
  EXPECT_EQ(described(cls("Cup")), (std::vector<std::string>{"Cup: \u2200 hasPart.Handle", "Cup: \u2203 hasPart.Handle", "Cup: \u2264 1 isOn",
                                                             "Cup: \u2264 0 inverse(isOn)"}));
}

TEST_F(ClassRestrictions, EquivalentClassConjunctsQualifiedCardinalitiesAndValues) {
  // Table ≡ Furniture ⊓ (= 4 hasPart.Leg): the conjunct is Table's restriction (the ⊑ direction), Furniture its parent.
  EXPECT_TRUE(onto->isSubClassOf(cls("Table"), cls("Furniture")));
  EXPECT_EQ(described(cls("Table")), (std::vector<std::string>{"Table: = 4 hasPart.Leg", "Table: \u2265 2 hasPart.Leg", "Table: isOn \u220b floor"}));
  const auto& t = onto->cls(cls("Table")).restrictions;
  EXPECT_EQ(t[0].kind, ClassRestriction::Kind::Exactly);
  EXPECT_EQ(t[1].kind, ClassRestriction::Kind::Min);
  EXPECT_EQ(t[1].cardinality, 2);
  EXPECT_EQ(t[2].kind, ClassRestriction::Kind::HasValue);
  EXPECT_EQ(t[2].value, "http://example.org/t#floor");
}

TEST_F(ClassRestrictions, ASubclassInheritsItsSuperclassesRestrictions) {
  EXPECT_TRUE(onto->cls(cls("Mug")).restrictions.empty());
  const std::vector<std::string> mug = described(cls("Mug"));
  ASSERT_EQ(mug.size(), 4u);
  EXPECT_EQ(mug[0], "Cup: \u2200 hasPart.Handle");
  EXPECT_TRUE(described(cls("Handle")).empty());
}

TEST_F(ClassRestrictions, WhatCannotBeReadIsReportedWithItsReason) {
  EXPECT_TRUE(onto->cls(cls("Odd")).restrictions.empty());
  std::vector<std::string> odd;
  for (const OntologyNote& n : onto->report())
    if (n.entity == "Odd") odd.push_back(n.message);
  ASSERT_EQ(odd.size(), 4u);
  EXPECT_THAT(odd[0], HasSubstr("superclass a restriction on colour, which is not an object property is not used"));
  EXPECT_THAT(odd[1], HasSubstr("whose number is \"many\""));
  EXPECT_THAT(odd[2], HasSubstr("a qualified cardinality restriction without owl:onClass"));
  EXPECT_THAT(odd[3], HasSubstr("a restriction whose filler is owl:someValuesFrom restriction on"));
  // The ones read and used leave no note; an upper bound above one is used by nothing, and says so.
  for (const OntologyNote& n : onto->report()) EXPECT_NE(n.entity, "Cup") << n.message;
  bool listed = false;
  for (const OntologyNote& n : onto->report())
    listed = listed || (n.entity == "Table" && n.message.find("= 4 hasPart.Leg is used as an expected relation; its upper bound is not used") != std::string::npos);
  EXPECT_TRUE(listed);
}

}  // namespace
}  // namespace ogsgg
