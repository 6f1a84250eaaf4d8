// RDF in the syntax OGSGG_FUZZ_SYNTAX names (0 RDF/XML, 1 Turtle, 2 N-Triples), then the ontology built on it; when
// it is small, its constraint tensor under the restrictions semantics (every cell, and why a false one is false) and
// the closure and violations of a scene with one object per class and a ring of triplets of every predicate, so that
// class restrictions and property chains run on whatever the fuzzer makes of them.
#include "core/ontology/constraint_tensor.h"
#include "core/ontology/ontology.h"
#include "core/ontology/rdf_graph.h"
#include "core/ontology/reasoner.h"

namespace {

void exercise(const ogsgg::Ontology& onto) {
  const int n = onto.classCount(), P = onto.propertyCount();
  if (n == 0 || n > 40 || P == 0 || P > 16) return;
  std::vector<int> all(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) all[static_cast<size_t>(i)] = i;
  const ogsgg::ConstraintTensor c = ogsgg::ConstraintTensor::build(onto, all, ogsgg::Semantics::Restrictions);
  uint64_t allowed = 0;
  for (int s = 0; s < n; ++s)
    for (int o = 0; o < n; ++o)
      for (int p = 0; p < P; ++p) {
        allowed += c.allowed(s, o, p);
        if (!c.allowed(s, o, p) && (s + o + p) % 7 == 0) (void)c.explain(onto, s, o, p);
      }
  if (allowed != c.countAllowed()) __builtin_trap();  // the count and the cells must agree
  std::vector<std::string> classes, predicates;
  for (const ogsgg::OntologyClass& k : onto.classes()) classes.push_back(k.label);
  for (const ogsgg::ObjectProperty& p : onto.properties()) predicates.push_back(p.label);
  const ogsgg::Vocabulary cv(classes), pv(predicates);
  ogsgg::SceneGraph g;
  for (int i = 0; i < n; ++i) g.objects.push_back({i, {0, 0, 1, 1}});
  for (int p = 0; p < P; ++p)
    for (int i = 0; i < n; ++i) g.triplets.push_back({i, p, (i + 1 + p) % n});
  const ogsgg::Reasoner reasoner(onto, ogsgg::SceneBinding::bind(onto, cv, pv));
  std::vector<ogsgg::Implication> why;
  (void)reasoner.closure(g, {}, &why);
  (void)reasoner.violations(g);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const ogsgg::RdfSyntax syntax = OGSGG_FUZZ_SYNTAX == 0 ? ogsgg::RdfSyntax::RdfXml : OGSGG_FUZZ_SYNTAX == 1 ? ogsgg::RdfSyntax::Turtle : ogsgg::RdfSyntax::NTriples;
  ogsgg::RdfGraph graph;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  if (graph.addText(text, "fuzz.owl", {syntax, "http://example.org/fuzz"}))
    if (auto onto = ogsgg::Ontology::fromGraph(graph)) exercise(*onto);
  return 0;
}
