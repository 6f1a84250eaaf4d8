// RDF in the syntax OGSGG_FUZZ_SYNTAX names (0 RDF/XML, 1 Turtle, 2 N-Triples), then the ontology built on it.
#include "core/ontology/ontology.h"
#include "core/ontology/rdf_graph.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const ogsgg::RdfSyntax syntax = OGSGG_FUZZ_SYNTAX == 0 ? ogsgg::RdfSyntax::RdfXml : OGSGG_FUZZ_SYNTAX == 1 ? ogsgg::RdfSyntax::Turtle : ogsgg::RdfSyntax::NTriples;
  ogsgg::RdfGraph graph;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (graph.addText(text, "fuzz.owl", {syntax, "http://example.org/fuzz"})) (void)ogsgg::Ontology::fromGraph(graph);
  return 0;
}
