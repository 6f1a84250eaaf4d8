// Ontology::matchClasses / matchProperties (many names at once) give exactly what matchClass /
// matchProperty give one name at a time: labels in any language, CamelCase and underscores ignored,
// IRI fragments when no label matches, ambiguity, undeclared classes left out.
#include "core/ontology/ontology.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/ontology/turtle_fixture.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

const char* kTricky = R"(
@prefix : <http://example.org/t#> .
@prefix owl: <http://www.w3.org/2002/07/owl#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
:Seat a owl:Class ; rdfs:label "seat" .
:Bench a owl:Class ; rdfs:label "seat", "bench"@en, "Bank"@de .
:DiningTable a owl:Class .
:Sofa a owl:Class ; rdfs:label "canapé"@fr .
:Ghost rdfs:subClassOf :Seat .
:sitsOn a owl:ObjectProperty ; rdfs:label "sits on" .
:sits_on_top a owl:ObjectProperty .
:leansOn a owl:ObjectProperty ; rdfs:label "leans on", "rests on" .
:restsOn a owl:ObjectProperty ; rdfs:label "rests on" .
)";

void expectSameMatches(const Ontology& onto, const std::vector<std::string>& names) {
  const std::vector<NameMatch> classes = onto.matchClasses(names), properties = onto.matchProperties(names);
  ASSERT_EQ(classes.size(), names.size());
  ASSERT_EQ(properties.size(), names.size());
  for (size_t i = 0; i < names.size(); ++i) {
    const NameMatch c = onto.matchClass(names[i]), p = onto.matchProperty(names[i]);
    EXPECT_EQ(classes[i].index, c.index) << names[i];
    EXPECT_EQ(classes[i].candidates, c.candidates) << names[i];
    EXPECT_EQ(properties[i].index, p.index) << names[i];
    EXPECT_EQ(properties[i].candidates, p.candidates) << names[i];
  }
}

TEST(NameMatching, ManyAtOnceEqualsOneByOne) {
  auto onto = test::turtleOntology(kTricky);
  ASSERT_TRUE(onto) << onto.error().what();
  expectSameMatches(*onto, {"seat", "Seat", "bench", "BANK", "dining table", "DiningTable", "dining_table", "Sofa", "canapé", "ghost",
                            "sits on", "sitsOn", "sits on top", "rests on", "leans on", "", "  ", "nothing", "Bench"});
  EXPECT_EQ(onto->matchClasses({"seat"})[0].candidates.size(), 2u);  // ambiguous: Seat and Bench
  EXPECT_FALSE(onto->matchClasses({"ghost"})[0].ok());                // used but never declared
}

TEST(NameMatching, TeresaLabelsAndFragments) {
  auto onto = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  ASSERT_TRUE(onto) << onto.error().what();
  std::vector<std::string> names;
  for (const OntologyClass& c : onto->classes()) names.insert(names.end(), {c.label, c.iri.substr(c.iri.find('#') + 1)});
  for (const ObjectProperty& p : onto->properties()) names.insert(names.end(), {p.label, p.iri.substr(p.iri.find('#') + 1)});
  expectSameMatches(*onto, names);
}

}  // namespace
}  // namespace ogsgg
