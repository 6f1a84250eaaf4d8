#include "core/ontology/rdf_graph.h"

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

std::string writeTemp(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(RdfGraph, SyntaxChosenByExtensionThenContent) {
  EXPECT_EQ(RdfGraph::detectSyntax("a.ttl", "<?xml"), RdfSyntax::Turtle);
  EXPECT_EQ(RdfGraph::detectSyntax("a.nt", ""), RdfSyntax::NTriples);
  EXPECT_EQ(RdfGraph::detectSyntax("a.owl", "  <?xml version=\"1.0\"?>"), RdfSyntax::RdfXml);
  EXPECT_EQ(RdfGraph::detectSyntax("a.owl", "<!DOCTYPE rdf:RDF ["), RdfSyntax::RdfXml);
  EXPECT_EQ(RdfGraph::detectSyntax("a.owl", "@prefix : <http://x#> ."), RdfSyntax::Turtle);
  EXPECT_EQ(RdfGraph::detectSyntax("a.rdf", "@prefix"), RdfSyntax::RdfXml);
}

TEST(RdfGraph, TurtleListsResolvedWhateverTheOrder) {
  // Cells given tail first, before the triple that owns the list.
  const std::string ttl =
      "@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .\n"
      "_:c2 rdf:first <http://x/b> ; rdf:rest rdf:nil .\n"
      "_:c1 rdf:rest _:c2 ; rdf:first <http://x/a> .\n"
      "<http://x/s> <http://x/items> _:c1 .\n";
  RdfGraph g;
  ASSERT_TRUE(g.addText(ttl, "lists.ttl", {RdfSyntax::Turtle, "http://x/"}));
  const TermId s = g.findIri("http://x/s");
  const auto heads = g.objects(s, g.findIri("http://x/items"));
  ASSERT_EQ(heads.size(), 1u);
  const auto* items = g.list(heads[0]);
  ASSERT_NE(items, nullptr);
  ASSERT_EQ(items->size(), 2u);
  EXPECT_EQ(g.term((*items)[0]).value, "http://x/a");
  EXPECT_EQ(g.term((*items)[1]).value, "http://x/b");
}

TEST(RdfGraph, MalformedListIsAWarningNotAList) {
  const std::string ttl =
      "@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .\n"
      "_:c1 rdf:first <http://x/a> ; rdf:rest _:c1 .\n";
  RdfGraph g;
  ASSERT_TRUE(g.addText(ttl, "loop.ttl", {RdfSyntax::Turtle, "http://x/"}));
  EXPECT_EQ(g.list(g.triples().front().s), nullptr);
  ASSERT_FALSE(g.warnings().empty());
  EXPECT_NE(g.warnings().front().message.find("loops back"), std::string::npos);
}

TEST(RdfGraph, BlankNodesStayDistinctAcrossFiles) {
  const std::string ttl = "_:b1 <http://x/p> <http://x/o> .\n";
  RdfGraph g;
  ASSERT_TRUE(g.addText(ttl, "one.ttl", {RdfSyntax::Turtle, "http://x/"}));
  ASSERT_TRUE(g.addText(ttl, "two.ttl", {RdfSyntax::Turtle, "http://x/"}));
  ASSERT_EQ(g.triples().size(), 2u);
  EXPECT_NE(g.triples()[0].s, g.triples()[1].s);
  EXPECT_EQ(g.files().size(), 2u);
}

TEST(RdfGraph, ExplicitBaseResolvesRelativeIris) {
  RdfGraph g;
  ASSERT_TRUE(g.addText("<#a> <#p> <#b> .\n", "rel.ttl", {RdfSyntax::Turtle, "http://example.org/base"}));
  EXPECT_NE(g.findIri("http://example.org/base#a"), kNoTerm);
}

TEST(RdfGraph, DefaultBaseIsTheFileIri) {
  const std::string dir = test::scratchDir("rdf-base");
  const std::string path = writeTemp(dir, "rel.ttl", "<#a> <#p> <#b> .\n");
  auto g = RdfGraph::parseFile(path);
  ASSERT_TRUE(g) << g.error().what();
  EXPECT_NE(g->findIri("file://" + std::filesystem::absolute(path).string() + "#a"), kNoTerm);
}

TEST(RdfGraph, FailedParseLeavesTheGraphUnchanged) {
  RdfGraph g;
  ASSERT_TRUE(g.addText("<http://x/a> <http://x/p> <http://x/b> .\n", "good.ttl", {RdfSyntax::Turtle, "http://x/"}));
  const auto before = g.triples().size();
  // Two good triples, then an error: Raptor has already delivered the good ones.
  auto s = g.addText("<http://x/c> <http://x/p> <http://x/d> .\n<http://x/e> <http://x/p> <http://x/f> .\n<http://x/g> <http://x/p> .\n",
                     "bad.ttl", {RdfSyntax::Turtle, "http://x/"});
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().file, "bad.ttl");
  EXPECT_EQ(s.error().line, 3);
  EXPECT_EQ(g.triples().size(), before);
  EXPECT_EQ(g.findIri("http://x/c"), kNoTerm);
  EXPECT_EQ(g.files().size(), 1u);
}

TEST(RdfGraph, ExternalEntitiesAreNotLoaded) {
  const std::string dir = test::scratchDir("rdf-xxe");
  writeTemp(dir, "secret.txt", "TOPSECRET");
  const std::string xml =
      "<?xml version=\"1.0\"?>\n"
      "<!DOCTYPE rdf:RDF [ <!ENTITY secret SYSTEM \"file://" + dir + "/secret.txt\"> ]>\n"
      "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\" xmlns:ex=\"http://x/\">\n"
      "  <rdf:Description rdf:about=\"http://x/a\"><ex:p>&secret;</ex:p></rdf:Description>\n"
      "</rdf:RDF>\n";
  const std::string path = writeTemp(dir, "xxe.owl", xml);
  auto g = RdfGraph::parseFile(path);
  if (g) {
    for (const RdfTriple& t : g->triples()) EXPECT_EQ(g->term(t.o).value.find("TOPSECRET"), std::string::npos);
  } else {
    SUCCEED() << "rejected: " << g.error().what();
  }
}

TEST(RdfGraph, LiteralsKeepLanguageAndDatatype) {
  RdfGraph g;
  ASSERT_TRUE(g.addText("<http://x/a> <http://x/l> \"silla\"@es, \"3\"^^<http://www.w3.org/2001/XMLSchema#int> .\n", "lit.ttl",
                        {RdfSyntax::Turtle, "http://x/"}));
  ASSERT_EQ(g.triples().size(), 2u);
  EXPECT_EQ(g.term(g.triples()[0].o).language, "es");
  EXPECT_EQ(g.term(g.triples()[1].o).datatype, "http://www.w3.org/2001/XMLSchema#int");
}

}  // namespace
}  // namespace ogsgg
