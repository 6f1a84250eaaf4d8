// Axiom changes proposed from annotation evidence, on a small ontology whose answer is known: robots sit on chairs
// (the domain of sitting on is person: widen it to their lowest common ancestor, agent), and people sit on two chairs
// at once in several images (sitting on is functional: drop it); a property the data never breaks gets nothing.

#include <gtest/gtest.h>

#include "core/curate/axiom_suggestions.h"
#include "core/ontology/rdf_graph.h"

namespace ogsgg {
namespace {

constexpr const char* kTurtle = R"(
@prefix : <http://ex.org/s#> .
@prefix owl: <http://www.w3.org/2002/07/owl#> .
@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .
:Agent a owl:Class ; rdfs:label "agent" .
:Person a owl:Class ; rdfs:label "person" ; rdfs:subClassOf :Agent .
:Robot a owl:Class ; rdfs:label "robot" ; rdfs:subClassOf :Agent .
:Furniture a owl:Class ; rdfs:label "furniture" .
:Chair a owl:Class ; rdfs:label "chair" ; rdfs:subClassOf :Furniture .
:Cup a owl:Class ; rdfs:label "cup" .
:sittingOn a owl:ObjectProperty, owl:FunctionalProperty ; rdfs:label "sitting on" ; rdfs:domain :Person ; rdfs:range :Furniture .
:holding a owl:ObjectProperty ; rdfs:label "holding" ; rdfs:domain :Agent ; rdfs:range :Cup .
)";

Ontology ontology() {
  RdfGraph graph;
  EXPECT_TRUE(graph.addText(kTurtle, "s.ttl", {RdfSyntax::Turtle, "http://ex.org/s"}));
  auto o = Ontology::fromGraph(graph);
  EXPECT_TRUE(o) << o.error().what();
  return std::move(o).value();
}

TEST(AxiomSuggestions, LowestCommonAncestor) {
  const Ontology o = ontology();
  auto cls = [&](const char* label) {
    for (int c = 0; c < o.classCount(); ++c)
      if (o.classes()[static_cast<size_t>(c)].label == label) return c;
    return -1;
  };
  EXPECT_EQ(lowestCommonAncestor(o, {cls("person"), cls("robot")}), cls("agent"));
  EXPECT_EQ(lowestCommonAncestor(o, {cls("person")}), cls("person"));
  EXPECT_EQ(lowestCommonAncestor(o, {cls("person"), cls("cup")}), -1);  // nothing lower than owl:Thing covers both
}

TEST(AxiomSuggestions, WidenTheDomainAndDropTheCharacteristicTheDataBreaks) {
  const Ontology o = ontology();
  Dataset ds;
  ds.classes = Vocabulary({"person", "robot", "chair", "cup"});
  ds.predicates = Vocabulary({"sitting on", "holding"});
  for (int i = 0; i < 4; ++i)  // a robot sitting on a chair, a person holding a cup: four images
    ds.images.push_back({"r" + std::to_string(i), 100, 100, {{1, {0, 0, 10, 10}, {}}, {2, {20, 0, 10, 10}, {}}, {0, {40, 0, 10, 10}, {}}, {3, {60, 0, 5, 5}, {}}},
                         {{0, 0, 1}, {2, 1, 3}}, {}});
  for (int i = 0; i < 3; ++i)  // a person on two chairs: three images
    ds.images.push_back({"p" + std::to_string(i), 100, 100, {{0, {0, 0, 10, 10}, {}}, {2, {20, 0, 10, 10}, {}}, {2, {40, 0, 10, 10}, {}}}, {{0, 0, 1}, {0, 0, 2}}, {}});
  const std::vector<AxiomProposal> proposals = suggestAxiomChanges(ds, o);
  ASSERT_EQ(proposals.size(), 2u);
  const AxiomProposal& widen = proposals[proposals[0].kind == AxiomProposal::Kind::WidenDomain ? 0 : 1];
  const AxiomProposal& drop = proposals[proposals[0].kind == AxiomProposal::Kind::WidenDomain ? 1 : 0];
  EXPECT_EQ(widen.kind, AxiomProposal::Kind::WidenDomain);
  EXPECT_EQ(o.property(widen.property).label, "sitting on");
  EXPECT_EQ(widen.support, 4u);
  EXPECT_EQ(widen.images, (std::vector<std::string>{"r0", "r1", "r2", "r3"}));
  ASSERT_GE(widen.to, 0);
  EXPECT_EQ(o.classes()[static_cast<size_t>(widen.to)].label, "agent");
  EXPECT_EQ(widen.summary, "widen the domain of sitting on from person to agent: 4 triplets in 4 images");
  EXPECT_EQ(drop.kind, AxiomProposal::Kind::DropCharacteristic);
  EXPECT_EQ(drop.characteristic, Characteristic::Functional);
  EXPECT_EQ(drop.support, 6u);
  EXPECT_EQ(drop.images.size(), 3u);
  // Support below the threshold: nothing.
  SuggestOptions strict;
  strict.minSupport = 7;
  EXPECT_TRUE(suggestAxiomChanges(ds, o, strict).empty());
  // Clean data (people on one chair each, holding cups): nothing to propose.
  Dataset clean = ds;
  clean.images.resize(0);
  for (int i = 0; i < 5; ++i)
    clean.images.push_back({"c" + std::to_string(i), 100, 100, {{0, {0, 0, 10, 10}, {}}, {2, {20, 0, 10, 10}, {}}, {3, {40, 0, 5, 5}, {}}}, {{0, 0, 1}, {0, 1, 2}}, {}});
  EXPECT_TRUE(suggestAxiomChanges(clean, o).empty());
}

TEST(AxiomSuggestions, TurtlePatchAndSparqlUpdateApplyToTheOntology) {
  const Ontology o = ontology();
  Dataset ds;
  ds.classes = Vocabulary({"person", "robot", "chair", "cup"});
  ds.predicates = Vocabulary({"sitting on", "holding"});
  for (int i = 0; i < 3; ++i)
    ds.images.push_back({"r" + std::to_string(i), 100, 100, {{1, {0, 0, 10, 10}, {}}, {2, {20, 0, 10, 10}, {}}, {2, {40, 0, 10, 10}, {}}},
                         {{0, 0, 1}, {0, 0, 2}}, {}});
  const std::vector<AxiomProposal> proposals = suggestAxiomChanges(ds, o);
  ASSERT_EQ(proposals.size(), 2u);
  const std::string patch = turtlePatch(proposals, o);
  EXPECT_NE(patch.find("# remove\n<http://ex.org/s#sittingOn> <http://www.w3.org/2000/01/rdf-schema#domain> <http://ex.org/s#Person> .\n"
                       "# add\n<http://ex.org/s#sittingOn> <http://www.w3.org/2000/01/rdf-schema#domain> <http://ex.org/s#Agent> .\n"),
            std::string::npos)
      << patch;
  EXPECT_NE(patch.find("<http://ex.org/s#sittingOn> <http://www.w3.org/1999/02/22-rdf-syntax-ns#type> <http://www.w3.org/2002/07/owl#FunctionalProperty> ."),
            std::string::npos);
  // The patch applied by hand to the ontology's text (its triples, as a patch tool would): the evidence is no longer refused.
  std::string patched = kTurtle;
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {":sittingOn a owl:ObjectProperty, owl:FunctionalProperty ; rdfs:label \"sitting on\" ; rdfs:domain :Person ;",
            ":sittingOn a owl:ObjectProperty ; rdfs:label \"sitting on\" ; rdfs:domain :Agent ;"}})
    patched.replace(patched.find(from), from.size(), to);
  RdfGraph graph;
  ASSERT_TRUE(graph.addText(patched, "patched.ttl", {RdfSyntax::Turtle, "http://ex.org/s"}));
  auto fixed = Ontology::fromGraph(graph);
  ASSERT_TRUE(fixed);
  EXPECT_TRUE(suggestAxiomChanges(ds, *fixed).empty());
  // The same through the graph: the patch applied to it, and each proposal's effect on C over the dataset's classes:
  // widening sitting on's domain to agent admits one cell, robot sitting on chair (the range stays furniture, and
  // person sitting on chair was allowed already).
  RdfGraph original;
  ASSERT_TRUE(original.addText(kTurtle, "s.ttl", {RdfSyntax::Turtle, "http://ex.org/s"}));
  auto viaGraph = patchedGraph(original, proposals, o);
  ASSERT_TRUE(viaGraph) << viaGraph.error().what();
  auto again = Ontology::fromGraph(*viaGraph);
  ASSERT_TRUE(again);
  EXPECT_TRUE(suggestAxiomChanges(ds, *again).empty());
  std::vector<AxiomProposal> measured = proposals;
  ASSERT_TRUE(measureEffects(measured, original, o, ds));
  for (const AxiomProposal& p : measured) {
    if (p.kind == AxiomProposal::Kind::WidenDomain) EXPECT_EQ(p.cellsAdded, 1) << p.summary;
    if (p.kind == AxiomProposal::Kind::DropCharacteristic) EXPECT_EQ(p.cellsAdded, 0) << p.summary;  // characteristics are not cells
    EXPECT_EQ(p.cellsRemoved, 0) << p.summary;
  }
  const std::string update = sparqlUpdate(proposals, o);
  EXPECT_EQ(update.rfind("DELETE DATA {\n", 0), 0u);
  EXPECT_NE(update.find("} ;\nINSERT DATA {\n  <http://ex.org/s#sittingOn> <http://www.w3.org/2000/01/rdf-schema#domain> <http://ex.org/s#Agent> .\n}"),
            std::string::npos)
      << update;
}

}  // namespace
}  // namespace ogsgg
