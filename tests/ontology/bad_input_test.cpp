// Bad input: every case is a clear error (or warning) naming the file, the line where known, and what is wrong.

#include <fstream>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/ontology/ontology.h"
#include "tests/ontology/turtle_fixture.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

std::string write(const std::string& name, const std::string& text) {
  static const std::string dir = test::scratchDir("bad-input");
  const std::string path = dir + "/" + name;
  std::ofstream(path) << text;
  return path;
}

TEST(BadInput, MissingFile) {
  auto r = Ontology::load("/nonexistent/onto.owl");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().what(), "/nonexistent/onto.owl: no such file");
}

TEST(BadInput, EmptyFile) {
  const std::string path = write("empty.owl", "  \n");
  auto r = Ontology::load(path);
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error().what(), HasSubstr(path + ": is empty"));
}

TEST(BadInput, NotRdf) {
  const std::string path = write("notes.owl", "These are my meeting notes, not an ontology.\n");
  auto r = Ontology::load(path);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().file, path);
  EXPECT_EQ(r.error().line, 1);
  EXPECT_THAT(r.error().message, HasSubstr("not valid Turtle"));
}

TEST(BadInput, TruncatedXml) {
  const std::string path = write("truncated.owl",
                                 "<?xml version=\"1.0\"?>\n"
                                 "<rdf:RDF xmlns:rdf=\"http://www.w3.org/1999/02/22-rdf-syntax-ns#\"\n"
                                 "         xmlns:owl=\"http://www.w3.org/2002/07/owl#\">\n"
                                 "  <owl:Class rdf:about=\"http://x/A\"/>\n"
                                 "  <owl:Class rdf:about=\"http://x/B\">\n");
  auto r = Ontology::load(path);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().file, path);
  EXPECT_THAT(r.error().message, HasSubstr("not valid RDF/XML"));
  EXPECT_GT(r.error().line, 0);
}

TEST(BadInput, TurtleSyntaxError) {
  const std::string path = write("broken.ttl",
                                 "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
                                 "<http://x/A> a owl:Class .\n"
                                 "<http://x/B> a owl:Class ;\n"
                                 "   rdfs:label \"b\" .\n");  // rdfs: was never declared
  auto r = Ontology::load(path);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().line, 4);
  EXPECT_THAT(r.error().what(), HasSubstr(path + ":4: not valid Turtle"));
  EXPECT_THAT(r.error().message, HasSubstr("rdfs"));
}

TEST(BadInput, OwlXmlIsNamed) {
  const std::string path = write("owlxml.owl",
                                 "<?xml version=\"1.0\"?>\n<Ontology xmlns=\"http://www.w3.org/2002/07/owl#\" "
                                 "ontologyIRI=\"http://x\">\n</Ontology>\n");
  auto r = Ontology::load(path);
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error().message, HasSubstr("OWL/XML"));
}

TEST(BadInput, RdfWithoutOntologyContent) {
  const std::string path = write("foaf.ttl", "<http://x/me> <http://xmlns.com/foaf/0.1/name> \"Me\" .\n");
  auto r = Ontology::load(path);
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error().message, HasSubstr("no OWL classes or object properties"));
}

TEST(BadInput, RangeNamingAnUndeclaredClassWarns) {
  auto r = test::turtleOntology(":Person a owl:Class .\n\n:holds a owl:ObjectProperty ;\n  rdfs:range :Grabable .\n");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->report().size(), 1u);
  const OntologyNote& n = r->report()[0];
  EXPECT_EQ(n.kind, OntologyNote::Kind::Warning);
  EXPECT_THAT(n.message, HasSubstr("<http://example.org/t#Grabable> is used as a class but never declared"));
  EXPECT_EQ(n.file, "case.ttl");
  EXPECT_EQ(n.line, 9);  // 5 prefix lines, then the body: the range is on its 4th line
  // Not part of the class list, and nothing satisfies it.
  EXPECT_EQ(r->declaredClasses().size(), 1u);
  EXPECT_FALSE(r->satisfiesAll(r->matchClass("Person").index, r->property(0).ranges));
}

TEST(BadInput, TwoClassesWithTheSameLabel) {
  auto r = test::turtleOntology(":Chair a owl:Class ; rdfs:label \"chair\" .\n:Seat a owl:Class ; rdfs:label \"Chair\" .\n");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->report().size(), 1u);
  EXPECT_THAT(r->report()[0].message, HasSubstr("<http://example.org/t#Chair> and <http://example.org/t#Seat> share the label"));
  const NameMatch m = r->matchClass("chair");
  EXPECT_FALSE(m.ok());
  EXPECT_EQ(m.candidates.size(), 2u);
}

TEST(BadInput, InverseOfAnUndeclaredProperty) {
  auto r = test::turtleOntology(":p a owl:ObjectProperty ; owl:inverseOf :q .\n");
  ASSERT_TRUE(r);
  ASSERT_EQ(r->report().size(), 1u);
  EXPECT_THAT(r->report()[0].text(), HasSubstr("not a declared object property"));
  EXPECT_TRUE(r->property(0).inverses.empty());
}

}  // namespace
}  // namespace ogsgg
