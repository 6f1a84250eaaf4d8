#pragma once
// Turns an RdfGraph into an Ontology: finds declarations, reads axioms, builds class
// expressions, and records what it cannot use. Internal to core/ontology.

#include <map>
#include <set>
#include <string>
#include <unordered_map>

#include "core/ontology/ontology.h"

namespace ogsgg {

class OntologyBuilder {
 public:
  explicit OntologyBuilder(const RdfGraph& graph);
  Result<Ontology> build();

 private:
  struct Iris;
  void collectTypes();
  void declareEntities();
  void readLabels();
  void readClassAxioms();
  void readPropertyAxioms();
  void warnSharedLabels();

  int classFor(TermId t, const RdfTriple& where);  // declared or implicit (with a warning)
  int propertyFor(TermId t) const;  // declared object property, or -1
  /** Parses a class expression; std::nullopt when unsupported, with the reason in `why`. */
  std::optional<ExprId> parseExpr(TermId t, const RdfTriple& where, std::string& why, int depth = 0);
  ExprId addExpr(ClassExpression e);
  /** An owl:Restriction (a blank node with owl:onProperty). */
  bool isRestriction(TermId t) const;
  std::optional<ClassRestriction> parseRestriction(TermId t, const RdfTriple& where, std::string& why);
  /** Parses restriction t as one of class cls's (a note when unsupported; a repeated one is kept once). */
  void addRestriction(int cls, TermId t, const RdfTriple& where, const char* axiom);
  std::string describeTerm(TermId t) const;
  std::string entityName(TermId t) const;
  bool hasType(TermId s, TermId type) const;
  void note(OntologyNote::Kind kind, std::string entity, std::string message, const RdfTriple& where);

  const RdfGraph& m_graph;
  Ontology m_onto;
  const Iris* m_iri = nullptr;
  std::unordered_map<TermId, std::set<TermId>> m_types;
  std::unordered_map<TermId, int> m_classOf;
  std::unordered_map<TermId, int> m_propertyOf;
  std::unordered_map<TermId, ExprId> m_exprCache;
  std::set<TermId> m_exprInProgress;
  std::set<std::string> m_noted;  // one note per distinct message
};

}  // namespace ogsgg
