#pragma once
// Builds ontologies from Turtle text for hand-made test cases.

#include <string>

#include <gtest/gtest.h>

#include "core/ontology/ontology.h"

namespace ogsgg::test {

inline const char* kPrefixes =
    "@prefix : <http://example.org/t#> .\n"
    "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
    "@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .\n"
    "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
    "@prefix xsd: <http://www.w3.org/2001/XMLSchema#> .\n";

/** Parses prefixes + body as Turtle; fails the test (and returns an error) if it does not load. */
inline Result<Ontology> turtleOntology(const std::string& body, const std::string& name = "case.ttl") {
  RdfGraph graph;
  RdfParseOptions opts;
  opts.syntax = RdfSyntax::Turtle;
  opts.baseIri = "http://example.org/t";
  if (auto s = graph.addText(std::string(kPrefixes) + body, name, opts); !s) return s.error();
  return Ontology::fromGraph(graph);
}

inline int classIndex(const Ontology& onto, const std::string& label) {
  const NameMatch m = onto.matchClass(label);
  EXPECT_TRUE(m.ok()) << "no single class labelled " << label;
  return m.index;
}

inline int propertyIndex(const Ontology& onto, const std::string& label) {
  const NameMatch m = onto.matchProperty(label);
  EXPECT_TRUE(m.ok()) << "no single property labelled " << label;
  return m.index;
}

}  // namespace ogsgg::test
