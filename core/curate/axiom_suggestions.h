#pragma once
// The ontology learns from the images (DESIGN.md "Curation", ontology repair from evidence) — first part: the axiom
// changes an annotation's refused triplets call for. The evidence is what the reasoner finds wrong in the annotated
// images (each violation names its axiom); a proposal is the smallest change that admits that evidence:
//   widen-domain / widen-range  the named domain (range) classes and the evidence's subject (object) classes, lifted
//                               to their lowest common ancestor (owl:Thing only when nothing lower covers them);
//   drop-characteristic         functional, inverse-functional, asymmetric, irreflexive that the data breaks.
// Each carries its support (triplets, images), confidence (the share of the axiom's uses in the data that stay within
// it after the change, i.e. how consistently the data asks for it) and the image ids. Thresholds: options.

#include <string>
#include <vector>

#include "core/ontology/ontology.h"
#include "core/ontology/rdf_graph.h"
#include "core/scene/dataset.h"
#include "core/util/parallel.h"

namespace ogsgg {

struct AxiomProposal {
  enum class Kind { WidenDomain, WidenRange, DropCharacteristic };
  Kind kind = Kind::WidenDomain;
  int property = -1;                    // ontology property
  Characteristic characteristic{};      // DropCharacteristic
  std::vector<int> from;                // Widen: the named classes of the current domain (range)
  int to = -1;                          // Widen: the class it becomes (−1: owl:Thing)
  size_t support = 0;                   // evidence triplets
  std::vector<std::string> images;      // the images they are in
  double confidence = 0;
  std::string summary;                  // one sentence for people
  // Its effect on C over the dataset's classes and predicates (measureEffects; −1: not measured).
  long cellsAdded = -1, cellsRemoved = -1;
};
const char* proposalKindName(AxiomProposal::Kind k);

struct SuggestOptions {
  size_t minSupport = 3;       // evidence triplets a proposal needs
  double minConfidence = 0.1;  // share of the property's triplets in the data that are evidence
  Semantics semantics = Semantics::Restrictions;
  RunOptions run;
};

/** Proposals, the best supported first. Classes and predicates the ontology does not know are left out. */
std::vector<AxiomProposal> suggestAxiomChanges(const Dataset& dataset, const Ontology& ontology, const SuggestOptions& options = {});

/** The proposals as a Turtle patch: per proposal a comment, then `# remove` and `# add` blocks of triples (full
    IRIs), for the simple forms — a domain or range stated as one named class on the property itself, a declared
    characteristic. A proposal of another form is said in its comment and left out of the blocks. */
std::string turtlePatch(const std::vector<AxiomProposal>& proposals, const Ontology& ontology);
/** The same as SPARQL 1.1 Update: DELETE DATA { … } ; INSERT DATA { … }. */
std::string sparqlUpdate(const std::vector<AxiomProposal>& proposals, const Ontology& ontology);
/** A table for people: each change with its support, images, confidence and effect on C. */
std::string proposalsMarkdown(const std::vector<AxiomProposal>& proposals, const Ontology& ontology);

/** The ontology graph with the proposals' patch applied (their # remove triples taken out, # add put in). */
Result<RdfGraph> patchedGraph(const RdfGraph& graph, const std::vector<AxiomProposal>& proposals, const Ontology& ontology);
/** Each proposal's cells of C added and removed, over the dataset's vocabularies: C of the ontology with that one
    proposal's patch applied against C of `graph`'s. */
Status measureEffects(std::vector<AxiomProposal>& proposals, const RdfGraph& graph, const Ontology& ontology, const Dataset& dataset,
                      Semantics semantics = Semantics::Restrictions);

/** The lowest named class every one of `classes` is a subclass of (itself included), or −1 for owl:Thing; among
    several such, the one with the most ancestors (the deepest), then the lowest index. */
int lowestCommonAncestor(const Ontology& ontology, const std::vector<int>& classes);

}  // namespace ogsgg
