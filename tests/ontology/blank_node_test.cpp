// Blank nodes as other tools write them: OWLAPI (Protégé) names a shared anonymous expression
// rdf:nodeID="genid<N>", the very names Raptor gives the anonymous nodes it makes itself. The two
// must stay distinct, or the class hierarchy and the tensor silently change.

#include <algorithm>
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "core/ontology/constraint_tensor.h"
#include "core/ontology/ontology.h"
#include "core/ontology/rdf_graph.h"

namespace ogsgg {
namespace {

Result<Ontology> parse(const std::string& text, RdfSyntax syntax, const std::string& name) {
  RdfGraph graph;
  if (auto s = graph.addText(text, name, {syntax, "http://ex.org/t"}); !s) return s.error();
  return Ontology::fromGraph(graph);
}

std::set<std::string> parentLabels(const Ontology& onto, const std::string& label) {
  const NameMatch m = onto.matchClass(label);
  EXPECT_TRUE(m.ok()) << label;
  std::set<std::string> out;
  if (!m.ok()) return out;
  for (int p : onto.cls(m.index).parents) out.insert(onto.cls(p).label);
  return out;
}

bool isSub(const Ontology& onto, const std::string& sub, const std::string& super) {
  return onto.isSubClassOf(onto.matchClass(sub).index, onto.matchClass(super).index);
}

// The minimal case of the bug report: C ⊑ ∃p.B through rdf:nodeID="genid1", beside an inline
// B ⊑ A ⊓ ∃p.A whose anonymous nodes Raptor used to call genid1, genid2, ...
const char* kIssueRdfXml = R"(<?xml version="1.0"?>
<rdf:RDF xmlns="http://ex.org/t#" xml:base="http://ex.org/t" xmlns:owl="http://www.w3.org/2002/07/owl#"
         xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#" xmlns:rdfs="http://www.w3.org/2000/01/rdf-schema#">
  <owl:Ontology rdf:about="http://ex.org/t"/>
  <owl:ObjectProperty rdf:about="http://ex.org/t#p"/>
  <owl:Class rdf:about="http://ex.org/t#A"/>
  <owl:Class rdf:about="http://ex.org/t#B">
    <rdfs:subClassOf><owl:Class><owl:intersectionOf rdf:parseType="Collection">
      <rdf:Description rdf:about="http://ex.org/t#A"/>
      <owl:Restriction><owl:onProperty rdf:resource="http://ex.org/t#p"/><owl:someValuesFrom rdf:resource="http://ex.org/t#A"/></owl:Restriction>
    </owl:intersectionOf></owl:Class></rdfs:subClassOf>
  </owl:Class>
  <owl:Class rdf:about="http://ex.org/t#C"><rdfs:subClassOf rdf:nodeID="genid1"/></owl:Class>
  <owl:Restriction rdf:nodeID="genid1"><owl:onProperty rdf:resource="http://ex.org/t#p"/>
    <owl:someValuesFrom rdf:resource="http://ex.org/t#B"/></owl:Restriction>
</rdf:RDF>
)";

const char* kIssueTurtle = R"(@prefix : <http://ex.org/t#> .
@prefix owl: <http://www.w3.org/2002/07/owl#> .
@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
<http://ex.org/t> a owl:Ontology .
:p a owl:ObjectProperty .
:A a owl:Class .
:B a owl:Class ; rdfs:subClassOf [ a owl:Class ; owl:intersectionOf ( :A [ a owl:Restriction ; owl:onProperty :p ; owl:someValuesFrom :A ] ) ] .
:C a owl:Class ; rdfs:subClassOf _:genid1 .
_:genid1 a owl:Restriction ; owl:onProperty :p ; owl:someValuesFrom :B .
_:genid2 a owl:Restriction ; owl:onProperty :p ; owl:someValuesFrom :C .
)";

TEST(BlankNodes, DocumentLabelsNeverMeetGeneratedNodesRdfXml) {
  auto onto = parse(kIssueRdfXml, RdfSyntax::RdfXml, "issue.owl");
  ASSERT_TRUE(onto) << onto.error().what();
  EXPECT_EQ(parentLabels(*onto, "C"), std::set<std::string>{});  // directly under owl:Thing
  EXPECT_FALSE(isSub(*onto, "C", "A"));
  EXPECT_EQ(parentLabels(*onto, "B"), std::set<std::string>{"A"});
}

TEST(BlankNodes, DocumentLabelsNeverMeetGeneratedNodesTurtle) {
  auto onto = parse(kIssueTurtle, RdfSyntax::Turtle, "issue.ttl");
  ASSERT_TRUE(onto) << onto.error().what();
  EXPECT_EQ(parentLabels(*onto, "C"), std::set<std::string>{});
  EXPECT_FALSE(isSub(*onto, "C", "A"));
  EXPECT_EQ(parentLabels(*onto, "B"), std::set<std::string>{"A"});
}

TEST(BlankNodes, GraphKeepsEveryAnonymousNodeApart) {
  // Count the blank nodes by what they are: 1 named restriction + 1 inline intersection + 1 inline
  // restriction + 2 list cells = 5 distinct nodes in the RDF/XML case.
  RdfGraph graph;
  ASSERT_TRUE(graph.addText(kIssueRdfXml, "issue.owl", {RdfSyntax::RdfXml, "http://ex.org/t"}));
  std::set<TermId> blanks;
  for (const RdfTriple& t : graph.triples())
    for (TermId x : {t.s, t.o})
      if (graph.isBlank(x)) blanks.insert(x);
  EXPECT_EQ(blanks.size(), 5u);
  // The document's own label survives (prefixed per file only), so messages can name it.
  bool named = false;
  for (TermId b : blanks) named = named || graph.term(b).value.ends_with("_genid1");
  EXPECT_TRUE(named);
}

TEST(BlankNodes, NTriplesLabelsStayTheirOwn) {
  RdfGraph graph;
  ASSERT_TRUE(graph.addText("_:genid1 <http://x/p> _:genid2 .\n_:genid2 <http://x/p> _:genid1 .\n", "n.nt",
                            {RdfSyntax::NTriples, "http://x/"}));
  ASSERT_EQ(graph.triples().size(), 2u);
  EXPECT_EQ(graph.triples()[0].s, graph.triples()[1].o);
  EXPECT_EQ(graph.triples()[0].o, graph.triples()[1].s);
  EXPECT_NE(graph.triples()[0].s, graph.triples()[0].o);
}

// As Protégé 5 (OWLAPI's RDF/XML writer) saves an ontology whose axioms carry annotations: the
// annotated axiom's anonymous target is written once with rdf:nodeID and referenced again from an
// owl:Axiom node, which is itself anonymous, as are the list cells and inline restrictions.
const char* kProtegeAnnotated = R"(<?xml version="1.0"?>
<rdf:RDF xmlns="http://ex.org/robot#"
     xml:base="http://ex.org/robot"
     xmlns:owl="http://www.w3.org/2002/07/owl#"
     xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#"
     xmlns:xml="http://www.w3.org/XML/1998/namespace"
     xmlns:xsd="http://www.w3.org/2001/XMLSchema#"
     xmlns:rdfs="http://www.w3.org/2000/01/rdf-schema#">
    <owl:Ontology rdf:about="http://ex.org/robot">
        <rdfs:comment>Annotated axioms, as Protégé saves them</rdfs:comment>
    </owl:Ontology>

    <!-- Book comes first here so that its inline intersection is the first node Raptor names
         itself: by default "genid1", the label Chair's restriction has below. -->
    <owl:Class rdf:about="http://ex.org/robot#Book">
        <rdfs:subClassOf>
            <owl:Class>
                <owl:intersectionOf rdf:parseType="Collection">
                    <rdf:Description rdf:about="http://ex.org/robot#SmallObject"/>
                    <owl:Restriction>
                        <owl:onProperty rdf:resource="http://ex.org/robot#on"/>
                        <owl:someValuesFrom rdf:resource="http://ex.org/robot#Table"/>
                    </owl:Restriction>
                </owl:intersectionOf>
            </owl:Class>
        </rdfs:subClassOf>
    </owl:Class>

    <!-- Object Properties -->

    <!-- http://ex.org/robot#holding -->
    <owl:ObjectProperty rdf:about="http://ex.org/robot#holding">
        <rdfs:domain rdf:resource="http://ex.org/robot#Person"/>
        <rdfs:range rdf:resource="http://ex.org/robot#SmallObject"/>
        <rdfs:label xml:lang="en">holding</rdfs:label>
    </owl:ObjectProperty>
    <owl:Axiom>
        <owl:annotatedSource rdf:resource="http://ex.org/robot#holding"/>
        <owl:annotatedProperty rdf:resource="http://www.w3.org/2000/01/rdf-schema#domain"/>
        <owl:annotatedTarget rdf:resource="http://ex.org/robot#Person"/>
        <rdfs:comment>only a person holds things</rdfs:comment>
    </owl:Axiom>

    <!-- http://ex.org/robot#on -->
    <owl:ObjectProperty rdf:about="http://ex.org/robot#on">
        <rdfs:domain rdf:resource="http://ex.org/robot#SmallObject"/>
        <rdfs:range rdf:resource="http://ex.org/robot#Table"/>
        <rdfs:label xml:lang="en">on</rdfs:label>
    </owl:ObjectProperty>

    <!-- http://ex.org/robot#sittingOn -->
    <owl:ObjectProperty rdf:about="http://ex.org/robot#sittingOn">
        <rdf:type rdf:resource="http://www.w3.org/2002/07/owl#FunctionalProperty"/>
        <rdfs:domain rdf:resource="http://ex.org/robot#Person"/>
        <rdfs:range rdf:nodeID="genid5"/>
        <rdfs:label xml:lang="en">sitting on</rdfs:label>
    </owl:ObjectProperty>
    <owl:Class rdf:nodeID="genid5">
        <owl:unionOf rdf:parseType="Collection">
            <rdf:Description rdf:about="http://ex.org/robot#Chair"/>
            <rdf:Description rdf:about="http://ex.org/robot#Sofa"/>
        </owl:unionOf>
    </owl:Class>
    <owl:Axiom>
        <owl:annotatedSource rdf:resource="http://ex.org/robot#sittingOn"/>
        <owl:annotatedProperty rdf:resource="http://www.w3.org/2000/01/rdf-schema#range"/>
        <owl:annotatedTarget rdf:nodeID="genid5"/>
        <rdfs:comment>seats only</rdfs:comment>
    </owl:Axiom>

    <!-- http://ex.org/robot#supports -->
    <owl:ObjectProperty rdf:about="http://ex.org/robot#supports">
        <rdfs:label xml:lang="en">supports</rdfs:label>
    </owl:ObjectProperty>

    <!-- Classes -->

    <!-- http://ex.org/robot#Chair -->
    <owl:Class rdf:about="http://ex.org/robot#Chair">
        <rdfs:subClassOf rdf:resource="http://ex.org/robot#Furniture"/>
        <rdfs:subClassOf rdf:nodeID="genid1"/>
    </owl:Class>
    <owl:Restriction rdf:nodeID="genid1">
        <owl:onProperty rdf:resource="http://ex.org/robot#supports"/>
        <owl:someValuesFrom rdf:resource="http://ex.org/robot#Person"/>
    </owl:Restriction>
    <owl:Axiom>
        <owl:annotatedSource rdf:resource="http://ex.org/robot#Chair"/>
        <owl:annotatedProperty rdf:resource="http://www.w3.org/2000/01/rdf-schema#subClassOf"/>
        <owl:annotatedTarget rdf:nodeID="genid1"/>
        <rdfs:comment>a chair is for sitting</rdfs:comment>
    </owl:Axiom>

    <!-- http://ex.org/robot#Cup -->
    <owl:Class rdf:about="http://ex.org/robot#Cup">
        <rdfs:subClassOf rdf:resource="http://ex.org/robot#SmallObject"/>
        <rdfs:subClassOf rdf:nodeID="genid2"/>
    </owl:Class>
    <owl:Restriction rdf:nodeID="genid2">
        <owl:onProperty rdf:resource="http://ex.org/robot#on"/>
        <owl:someValuesFrom rdf:resource="http://ex.org/robot#Table"/>
    </owl:Restriction>
    <owl:Axiom>
        <owl:annotatedSource rdf:resource="http://ex.org/robot#Cup"/>
        <owl:annotatedProperty rdf:resource="http://www.w3.org/2000/01/rdf-schema#subClassOf"/>
        <owl:annotatedTarget rdf:nodeID="genid2"/>
    </owl:Axiom>

    <!-- http://ex.org/robot#Furniture -->
    <owl:Class rdf:about="http://ex.org/robot#Furniture"/>

    <!-- http://ex.org/robot#Person -->
    <owl:Class rdf:about="http://ex.org/robot#Person">
        <owl:disjointWith rdf:resource="http://ex.org/robot#Furniture"/>
    </owl:Class>

    <!-- http://ex.org/robot#SmallObject -->
    <owl:Class rdf:about="http://ex.org/robot#SmallObject"/>

    <!-- http://ex.org/robot#Sofa -->
    <owl:Class rdf:about="http://ex.org/robot#Sofa">
        <owl:equivalentClass rdf:nodeID="genid4"/>
    </owl:Class>
    <owl:Class rdf:nodeID="genid4">
        <owl:intersectionOf rdf:parseType="Collection">
            <rdf:Description rdf:about="http://ex.org/robot#Furniture"/>
            <owl:Restriction>
                <owl:onProperty rdf:resource="http://ex.org/robot#supports"/>
                <owl:minQualifiedCardinality rdf:datatype="http://www.w3.org/2001/XMLSchema#nonNegativeInteger">2</owl:minQualifiedCardinality>
                <owl:onClass rdf:resource="http://ex.org/robot#Person"/>
            </owl:Restriction>
        </owl:intersectionOf>
    </owl:Class>
    <owl:Axiom>
        <owl:annotatedSource rdf:resource="http://ex.org/robot#Sofa"/>
        <owl:annotatedProperty rdf:resource="http://www.w3.org/2002/07/owl#equivalentClass"/>
        <owl:annotatedTarget rdf:nodeID="genid4"/>
        <rdfs:comment>seats two or more</rdfs:comment>
    </owl:Axiom>

    <!-- http://ex.org/robot#Table -->
    <owl:Class rdf:about="http://ex.org/robot#Table">
        <rdfs:subClassOf rdf:resource="http://ex.org/robot#Furniture"/>
    </owl:Class>
</rdf:RDF>
<!-- Generated by the OWL API (version 4.5.9.2019-02-01T07:24:44Z) https://github.com/owlcs/owlapi -->
)";

TEST(BlankNodes, ProtegeAnnotatedAxiomsKeepTheHierarchyAndTensor) {
  auto onto = parse(kProtegeAnnotated, RdfSyntax::RdfXml, "robot.owl");
  ASSERT_TRUE(onto) << onto.error().what();
  ASSERT_EQ(onto->classCount(), 8);
  ASSERT_EQ(onto->propertyCount(), 4);
  using Parents = std::set<std::string>;
  EXPECT_EQ(parentLabels(*onto, "Book"), Parents{"SmallObject"});
  EXPECT_EQ(parentLabels(*onto, "Chair"), Parents{"Furniture"});
  EXPECT_EQ(parentLabels(*onto, "Cup"), Parents{"SmallObject"});
  EXPECT_EQ(parentLabels(*onto, "Sofa"), Parents{"Furniture"});
  EXPECT_EQ(parentLabels(*onto, "Table"), Parents{"Furniture"});
  for (const char* root : {"Furniture", "Person", "SmallObject"}) EXPECT_EQ(parentLabels(*onto, root), Parents{}) << root;
  EXPECT_TRUE(onto->areDisjoint(onto->matchClass("Chair").index, onto->matchClass("Person").index));
  EXPECT_TRUE(onto->property(onto->matchProperty("sitting on").index).has(Characteristic::Functional));

  const ConstraintTensor c = ConstraintTensor::build(*onto, onto->declaredClasses());
  std::set<std::tuple<std::string, std::string, std::string>> allowed;
  for (int s = 0; s < c.classCount(); ++s)
    for (int o = 0; o < c.classCount(); ++o)
      for (int p = 0; p < c.predicateCount(); ++p)
        if (c.allowed(s, o, p))
          allowed.emplace(onto->cls(c.ontologyClass(s)).label, onto->property(p).label, onto->cls(c.ontologyClass(o)).label);
  const std::set<std::tuple<std::string, std::string, std::string>> expected{
      {"Person", "holding", "Book"},     {"Person", "holding", "Cup"},     {"Person", "holding", "SmallObject"},
      {"Book", "on", "Table"},           {"Cup", "on", "Table"},           {"SmallObject", "on", "Table"},
      {"Person", "sitting on", "Chair"}, {"Person", "sitting on", "Sofa"},
  };
  // supports has no domain or range: every pair.
  std::set<std::tuple<std::string, std::string, std::string>> withoutSupports;
  int supports = 0;
  for (const auto& cell : allowed) {
    if (std::get<1>(cell) == "supports")
      ++supports;
    else
      withoutSupports.insert(cell);
  }
  EXPECT_EQ(withoutSupports, expected);
  EXPECT_EQ(supports, 64);
}

}  // namespace
}  // namespace ogsgg
