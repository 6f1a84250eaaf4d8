#include "core/ontology/ontology_builder.h"

#include <algorithm>
#include <charconv>
#include <filesystem>

#include "core/util/text.h"

namespace ogsgg {

struct OntologyBuilder::Iris {
  TermId type, label, subClassOf, equivalentClass, disjointWith, members, disjointUnionOf, inverseOf, subPropertyOf,
      equivalentProperty, domain, range, unionOf, intersectionOf, complementOf, oneOf, onProperty, propertyChain;
  TermId allValuesFrom, someValuesFrom, hasValue, maxCardinality, minCardinality, cardinality, maxQualifiedCardinality,
      minQualifiedCardinality, qualifiedCardinality, onClass;
  TermId owlClass, rdfsClass, objectProperty, datatypeProperty, annotationProperty, functional, inverseFunctional,
      transitive, symmetric, asymmetric, reflexive, irreflexive, allDisjointClasses, restriction, datatype, thing,
      nothing, topObjectProperty, bottomObjectProperty, ontology, rdfsLiteral;

  explicit Iris(const RdfGraph& g) {
    const std::string rdf(vocab::kRdf), rdfs(vocab::kRdfs), owl(vocab::kOwl);
    auto f = [&](const std::string& iri) { return g.findIri(iri); };
    type = f(rdf + "type");
    label = f(rdfs + "label");
    subClassOf = f(rdfs + "subClassOf");
    equivalentClass = f(owl + "equivalentClass");
    disjointWith = f(owl + "disjointWith");
    members = f(owl + "members");
    disjointUnionOf = f(owl + "disjointUnionOf");
    inverseOf = f(owl + "inverseOf");
    subPropertyOf = f(rdfs + "subPropertyOf");
    equivalentProperty = f(owl + "equivalentProperty");
    domain = f(rdfs + "domain");
    range = f(rdfs + "range");
    unionOf = f(owl + "unionOf");
    intersectionOf = f(owl + "intersectionOf");
    complementOf = f(owl + "complementOf");
    oneOf = f(owl + "oneOf");
    onProperty = f(owl + "onProperty");
    propertyChain = f(owl + "propertyChainAxiom");
    allValuesFrom = f(owl + "allValuesFrom");
    someValuesFrom = f(owl + "someValuesFrom");
    hasValue = f(owl + "hasValue");
    maxCardinality = f(owl + "maxCardinality");
    minCardinality = f(owl + "minCardinality");
    cardinality = f(owl + "cardinality");
    maxQualifiedCardinality = f(owl + "maxQualifiedCardinality");
    minQualifiedCardinality = f(owl + "minQualifiedCardinality");
    qualifiedCardinality = f(owl + "qualifiedCardinality");
    onClass = f(owl + "onClass");
    owlClass = f(owl + "Class");
    rdfsClass = f(rdfs + "Class");
    objectProperty = f(owl + "ObjectProperty");
    datatypeProperty = f(owl + "DatatypeProperty");
    annotationProperty = f(owl + "AnnotationProperty");
    functional = f(owl + "FunctionalProperty");
    inverseFunctional = f(owl + "InverseFunctionalProperty");
    transitive = f(owl + "TransitiveProperty");
    symmetric = f(owl + "SymmetricProperty");
    asymmetric = f(owl + "AsymmetricProperty");
    reflexive = f(owl + "ReflexiveProperty");
    irreflexive = f(owl + "IrreflexiveProperty");
    allDisjointClasses = f(owl + "AllDisjointClasses");
    restriction = f(owl + "Restriction");
    datatype = f(rdfs + "Datatype");
    thing = f(owl + "Thing");
    nothing = f(owl + "Nothing");
    topObjectProperty = f(owl + "topObjectProperty");
    bottomObjectProperty = f(owl + "bottomObjectProperty");
    ontology = f(owl + "Ontology");
    rdfsLiteral = f(rdfs + "Literal");
  }
};

namespace {

bool isDatatypeIri(const std::string& iri) {
  return iri.starts_with("http://www.w3.org/2001/XMLSchema#") || iri == "http://www.w3.org/2000/01/rdf-schema#Literal" ||
         (iri.starts_with("http://www.w3.org/1999/02/22-rdf-syntax-ns#") && iri.ends_with("Literal"));
}

void addUnique(std::vector<int>& v, int x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

}  // namespace

OntologyBuilder::OntologyBuilder(const RdfGraph& graph) : m_graph(graph) {}

Result<Ontology> OntologyBuilder::build() {
  Iris iris(m_graph);
  m_iri = &iris;
  m_onto.m_files = m_graph.files();
  for (const RdfDiagnostic& w : m_graph.warnings())
    m_onto.m_report.push_back({OntologyNote::Kind::Warning, "", w.message, w.file, w.line});
  collectTypes();
  declareEntities();
  readLabels();
  readClassAxioms();
  readPropertyAxioms();
  warnSharedLabels();
  if (m_onto.m_classes.empty() && m_onto.m_properties.empty()) {
    const std::string file = m_graph.files().empty() ? std::string("(no file)") : m_graph.files().front();
    return makeFileError(file, "holds RDF but no OWL classes or object properties (" +
                                   std::to_string(m_graph.triples().size()) + " triples read)");
  }
  m_onto.finish();
  return std::move(m_onto);
}

void OntologyBuilder::note(OntologyNote::Kind kind, std::string entity, std::string message, const RdfTriple& where) {
  std::string key = entity + "\x1f" + message;
  if (!m_noted.insert(key).second) return;
  const std::string file = where.file < static_cast<int>(m_graph.files().size()) ? m_graph.files()[static_cast<size_t>(where.file)] : "";
  m_onto.m_report.push_back({kind, std::move(entity), std::move(message), file, where.line});
}

bool OntologyBuilder::hasType(TermId s, TermId type) const {
  if (type == kNoTerm) return false;
  auto it = m_types.find(s);
  return it != m_types.end() && it->second.count(type);
}

void OntologyBuilder::collectTypes() {
  if (m_iri->type == kNoTerm) return;
  for (const RdfTriple& t : m_graph.triples())
    if (t.p == m_iri->type) m_types[t.s].insert(t.o);
}

void OntologyBuilder::declareEntities() {
  const Iris& I = *m_iri;
  std::vector<std::pair<TermId, const RdfTriple*>> classTerms, propertyTerms;
  std::map<TermId, size_t> seenClass, seenProperty;  // term -> position in classTerms / propertyTerms
  // An entity declared in several files belongs to the first file that declares it, the main file first.
  auto remember = [](auto& seen, auto& terms, TermId term, const RdfTriple* where) {
    auto [it, fresh] = seen.emplace(term, terms.size());
    if (fresh) terms.emplace_back(term, where);
    else if (where->file < terms[it->second].second->file) terms[it->second].second = where;
  };
  for (const RdfTriple& t : m_graph.triples()) {
    if (t.p != I.type || !m_graph.isIri(t.s)) continue;
    if (t.o == I.ontology && m_onto.m_iri.empty()) m_onto.m_iri = m_graph.term(t.s).value;
    if ((t.o == I.owlClass || t.o == I.rdfsClass) && t.s != I.thing && t.s != I.nothing) {
      remember(seenClass, classTerms, t.s, &t);
      continue;
    }
    const bool objectType = t.o == I.objectProperty || t.o == I.inverseFunctional || t.o == I.transitive ||
                            t.o == I.symmetric || t.o == I.asymmetric || t.o == I.reflexive || t.o == I.irreflexive;
    const bool functionalOnly = t.o == I.functional && !hasType(t.s, I.datatypeProperty) && !hasType(t.s, I.annotationProperty);
    if ((objectType || functionalOnly) && t.s != I.topObjectProperty && t.s != I.bottomObjectProperty) {
      remember(seenProperty, propertyTerms, t.s, &t);
    } else if (t.o == I.datatypeProperty) {
      note(OntologyNote::Kind::Unsupported, entityName(t.s),
           "is a datatype property; scene graphs relate objects, so it is not a predicate", t);
    }
  }
  // Classes and properties are kept in label order, so that every syntax of one ontology gives the
  // same order (and the same tensor layout).
  auto sortKey = [this](TermId t) {
    std::string best;
    for (int i : m_graph.triplesAbout(t)) {
      const RdfTriple& tr = m_graph.triples()[static_cast<size_t>(i)];
      if (tr.p == m_iri->label && m_graph.term(tr.o).kind == RdfTerm::Kind::Literal) {
        best = matchKey(m_graph.term(tr.o).value);
        break;
      }
    }
    return std::make_pair(best.empty() ? matchKey(iriFragment(m_graph.term(t).value)) : best, m_graph.term(t).value);
  };
  auto byLabel = [&](const auto& a, const auto& b) { return sortKey(a.first) < sortKey(b.first); };
  std::sort(classTerms.begin(), classTerms.end(), byLabel);
  std::sort(propertyTerms.begin(), propertyTerms.end(), byLabel);
  auto declare = [](const auto& terms, auto& entities, auto& indexOf, const RdfGraph& graph) {
    for (auto [term, where] : terms) {
      typename std::decay_t<decltype(entities)>::value_type e;
      e.iri = graph.term(term).value;
      e.file = where->file;
      e.line = where->line;
      indexOf[term] = static_cast<int>(entities.size());
      entities.push_back(std::move(e));
    }
  };
  declare(classTerms, m_onto.m_classes, m_classOf, m_graph);
  declare(propertyTerms, m_onto.m_properties, m_propertyOf, m_graph);
}

std::string OntologyBuilder::entityName(TermId t) const {
  if (auto it = m_classOf.find(t); it != m_classOf.end() && !m_onto.m_classes[static_cast<size_t>(it->second)].label.empty())
    return m_onto.m_classes[static_cast<size_t>(it->second)].label;
  if (auto it = m_propertyOf.find(t); it != m_propertyOf.end() && !m_onto.m_properties[static_cast<size_t>(it->second)].label.empty())
    return m_onto.m_properties[static_cast<size_t>(it->second)].label;
  if (m_graph.isIri(t)) return iriFragment(m_graph.term(t).value);
  return "an anonymous expression";
}

void OntologyBuilder::readLabels() {
  auto fill = [&](TermId term, std::string& label, std::vector<std::string>& labels) {
    std::string untagged, english, other;
    for (int i : m_graph.triplesAbout(term)) {
      const RdfTriple& tr = m_graph.triples()[static_cast<size_t>(i)];
      if (tr.p != m_iri->label) continue;
      const RdfTerm& lit = m_graph.term(tr.o);
      if (lit.kind != RdfTerm::Kind::Literal || trim(lit.value).empty()) continue;
      const std::string text = trim(lit.value);
      if (std::find(labels.begin(), labels.end(), text) == labels.end()) labels.push_back(text);
      std::string lang = lit.language;
      std::transform(lang.begin(), lang.end(), lang.begin(), [](unsigned char ch) { return static_cast<char>(std::tolower(ch)); });
      if (lang.empty() && untagged.empty()) untagged = text;
      else if ((lang == "en" || lang.starts_with("en-")) && english.empty()) english = text;
      else if (other.empty()) other = text;
    }
    label = !untagged.empty() ? untagged : !english.empty() ? english : !other.empty() ? other : iriFragment(m_graph.term(term).value);
  };
  for (auto& [term, idx] : m_classOf) fill(term, m_onto.m_classes[static_cast<size_t>(idx)].label, m_onto.m_classes[static_cast<size_t>(idx)].labels);
  for (auto& [term, idx] : m_propertyOf)
    fill(term, m_onto.m_properties[static_cast<size_t>(idx)].label, m_onto.m_properties[static_cast<size_t>(idx)].labels);
}

int OntologyBuilder::classFor(TermId t, const RdfTriple& where) {
  if (auto it = m_classOf.find(t); it != m_classOf.end()) return it->second;
  OntologyClass c;
  c.iri = m_graph.term(t).value;
  c.label = iriFragment(c.iri);
  c.declared = false;
  c.file = where.file;
  c.line = where.line;
  const int idx = static_cast<int>(m_onto.m_classes.size());
  m_onto.m_classes.push_back(c);
  m_classOf[t] = idx;
  note(OntologyNote::Kind::Warning, c.label,
       "<" + c.iri + "> is used as a class but never declared (owl:Class): a typo? No declared class is below it "
       "unless an axiom says so, and it is left out of class lists",
       where);
  return idx;
}

int OntologyBuilder::propertyFor(TermId t) const {
  if (auto it = m_propertyOf.find(t); it != m_propertyOf.end()) return it->second;
  return -1;
}

ExprId OntologyBuilder::addExpr(ClassExpression e) {
  m_onto.m_exprs.push_back(std::move(e));
  return static_cast<ExprId>(m_onto.m_exprs.size() - 1);
}

std::string OntologyBuilder::describeTerm(TermId t) const {
  const Iris& I = *m_iri;
  for (int i : m_graph.triplesAbout(t)) {
    const RdfTriple& tr = m_graph.triples()[static_cast<size_t>(i)];
    if (tr.p == I.onProperty) {
      std::string kind = "restriction";
      for (int j : m_graph.triplesAbout(t)) {
        const std::string& p = m_graph.term(m_graph.triples()[static_cast<size_t>(j)].p).value;
        if (p.starts_with(std::string(vocab::kOwl)) && p != std::string(vocab::kOwl) + "onProperty")
          kind = "owl:" + p.substr(vocab::kOwl.size()) + " restriction";
      }
      return kind + " on " + entityName(tr.o);
    }
  }
  return "an unrecognised class expression";
}

std::optional<ExprId> OntologyBuilder::parseExpr(TermId t, const RdfTriple& where, std::string& why, int depth) {
  const Iris& I = *m_iri;
  if (depth > 64) {
    why = "class expression nested more than 64 levels deep";
    return std::nullopt;
  }
  if (m_graph.isIri(t)) {
    if (t == I.thing) return addExpr({ClassExpression::Kind::Thing, -1, {}});
    if (t == I.nothing) return addExpr({ClassExpression::Kind::Nothing, -1, {}});
    if (isDatatypeIri(m_graph.term(t).value) || hasType(t, I.datatype)) {
      why = "datatype " + iriFragment(m_graph.term(t).value) + " (a data range, not a class)";
      return std::nullopt;
    }
    return addExpr({ClassExpression::Kind::Named, classFor(t, where), {}});
  }
  if (!m_graph.isBlank(t)) {
    why = "a literal where a class was expected";
    return std::nullopt;
  }
  if (auto it = m_exprCache.find(t); it != m_exprCache.end()) return it->second;
  if (!m_exprInProgress.insert(t).second) {
    why = "a class expression that contains itself";
    return std::nullopt;
  }
  std::optional<ExprId> result;
  auto listOperands = [&](TermId head, ClassExpression::Kind kind, const char* name) -> std::optional<ExprId> {
    const std::vector<TermId>* items = m_graph.list(head);
    if (!items) {
      why = std::string(name) + " with a malformed RDF list";
      return std::nullopt;
    }
    ClassExpression e{kind, -1, {}};
    for (TermId item : *items) {
      auto sub = parseExpr(item, where, why, depth + 1);
      if (!sub) return std::nullopt;
      e.operands.push_back(*sub);
    }
    return addExpr(std::move(e));
  };
  bool recognised = false;
  for (int i : m_graph.triplesAbout(t)) {
    const RdfTriple& tr = m_graph.triples()[static_cast<size_t>(i)];
    if (tr.p == I.unionOf) {
      result = listOperands(tr.o, ClassExpression::Kind::Union, "owl:unionOf");
    } else if (tr.p == I.intersectionOf) {
      result = listOperands(tr.o, ClassExpression::Kind::Intersection, "owl:intersectionOf");
    } else if (tr.p == I.complementOf) {
      auto sub = parseExpr(tr.o, where, why, depth + 1);
      if (sub) result = addExpr({ClassExpression::Kind::Complement, -1, {*sub}});
    } else if (tr.p == I.oneOf) {
      why = hasType(t, I.datatype) ? "a data range enumeration (owl:oneOf of literals)" : "owl:oneOf (an enumeration of individuals)";
    } else if (tr.p == I.onProperty) {
      why = describeTerm(t);
    } else {
      continue;
    }
    recognised = true;
    break;
  }
  if (!recognised) why = hasType(t, I.datatype) ? "a datatype restriction" : describeTerm(t);
  m_exprInProgress.erase(t);
  if (result) m_exprCache[t] = *result;
  return result;
}

void OntologyBuilder::addRestriction(int cls, TermId t, const RdfTriple& where, const char* axiom) {
  std::string why;
  auto r = parseRestriction(t, where, why);
  OntologyClass& c = m_onto.m_classes[static_cast<size_t>(cls)];
  if (!r) {
    note(OntologyNote::Kind::Unsupported, c.label, std::string(axiom) + " " + why + " is not used", where);
    return;
  }
  // ∀, ≤ 0 and ≤ 1 prune (under the restrictions semantics), ∃ / ≥ n / hasValue are expected relations; an
  // upper bound above one is listed but used by nothing, and the report says so.
  const bool upper = r->kind == ClassRestriction::Kind::Max || r->kind == ClassRestriction::Kind::Exactly;
  if (upper && r->cardinality > 1 && r->kind == ClassRestriction::Kind::Max)
    note(OntologyNote::Kind::Unsupported, c.label,
         std::string(axiom) + " restriction " + m_onto.describe(*r) + " is listed, but only bounds of 0 and 1 prune", where);
  else if (r->kind == ClassRestriction::Kind::Exactly && r->cardinality > 1)
    note(OntologyNote::Kind::Unsupported, c.label,
         std::string(axiom) + " restriction " + m_onto.describe(*r) + " is used as an expected relation; its upper bound is not used (only 0 and 1 prune)",
         where);
  else if (r->kind == ClassRestriction::Kind::Min && r->cardinality == 0)
    note(OntologyNote::Kind::Warning, c.label, std::string(axiom) + " restriction " + m_onto.describe(*r) + " says nothing (every class satisfies it)", where);
  for (const ClassRestriction& have : c.restrictions)
    if (have.kind == r->kind && have.property == r->property && have.inverse == r->inverse && have.cardinality == r->cardinality &&
        have.filler == r->filler && have.value == r->value)
      return;
  c.restrictions.push_back(std::move(*r));
}

bool OntologyBuilder::isRestriction(TermId t) const { return m_graph.isBlank(t) && !m_graph.objects(t, m_iri->onProperty).empty(); }

std::optional<ClassRestriction> OntologyBuilder::parseRestriction(TermId t, const RdfTriple& where, std::string& why) {
  const Iris& I = *m_iri;
  auto one = [&](TermId p) -> std::optional<TermId> {
    const std::vector<TermId> v = p == kNoTerm ? std::vector<TermId>{} : m_graph.objects(t, p);
    if (v.empty()) return std::nullopt;
    return v.front();
  };
  ClassRestriction r;
  r.file = where.file < static_cast<int>(m_graph.files().size()) ? m_graph.files()[static_cast<size_t>(where.file)] : "";
  r.line = where.line;
  // The property: a named object property, or [owl:inverseOf p].
  const TermId on = *one(I.onProperty);
  TermId named = on;
  if (m_graph.isBlank(on)) {
    const std::vector<TermId> of = m_graph.objects(on, I.inverseOf);
    if (of.empty() || !m_graph.isIri(of.front())) {
      why = "a restriction on an anonymous property that is not [owl:inverseOf p]";
      return std::nullopt;
    }
    named = of.front();
    r.inverse = true;
  }
  r.property = propertyFor(named);
  if (r.property < 0) {
    why = "a restriction on " + entityName(named) + ", which is not an object property";
    return std::nullopt;
  }
  auto filler = [&](TermId f) -> bool {
    auto e = parseExpr(f, where, why, 1);
    if (!e) {
      why = "a restriction whose filler is " + why;
      return false;
    }
    r.filler = *e;
    return true;
  };
  auto count = [&](TermId lit) -> bool {
    const std::string& text = m_graph.term(lit).value;
    long long n = -1;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), n);
    if (m_graph.isIri(lit) || m_graph.isBlank(lit) || ec != std::errc() || end != text.data() + text.size() || n < 0 || n > 1'000'000) {
      why = "a cardinality restriction whose number is \"" + printable(text, 40) + "\" (not a whole number from 0)";
      return false;
    }
    r.cardinality = static_cast<int>(n);
    return true;
  };
  struct Cardinality {
    TermId property;
    ClassRestriction::Kind kind;
    bool qualified;  // with owl:onClass
  };
  const Cardinality cardinalities[] = {
      {I.maxCardinality, ClassRestriction::Kind::Max, false},         {I.minCardinality, ClassRestriction::Kind::Min, false},
      {I.cardinality, ClassRestriction::Kind::Exactly, false},        {I.maxQualifiedCardinality, ClassRestriction::Kind::Max, true},
      {I.minQualifiedCardinality, ClassRestriction::Kind::Min, true}, {I.qualifiedCardinality, ClassRestriction::Kind::Exactly, true}};
  if (auto f = one(I.allValuesFrom)) {
    r.kind = ClassRestriction::Kind::All;
    if (!filler(*f)) return std::nullopt;
    return r;
  }
  if (auto f = one(I.someValuesFrom)) {
    r.kind = ClassRestriction::Kind::Some;
    if (!filler(*f)) return std::nullopt;
    return r;
  }
  if (auto v = one(I.hasValue)) {
    r.kind = ClassRestriction::Kind::HasValue;
    if (!m_graph.isIri(*v)) {
      why = "an owl:hasValue restriction whose value is not an individual's IRI";
      return std::nullopt;
    }
    r.value = m_graph.term(*v).value;
    return r;
  }
  for (const Cardinality& c : cardinalities)
    if (auto n = one(c.property)) {
      r.kind = c.kind;
      if (!count(*n)) return std::nullopt;
      if (c.qualified) {
        const auto onClass = one(I.onClass);
        if (!onClass) {
          why = "a qualified cardinality restriction without owl:onClass";
          return std::nullopt;
        }
        if (!filler(*onClass)) return std::nullopt;
      }
      return r;
    }
  why = describeTerm(t);
  return std::nullopt;
}

void OntologyBuilder::readClassAxioms() {
  const Iris& I = *m_iri;
  auto namedClass = [&](TermId t) -> int {
    auto it = m_classOf.find(t);
    return it == m_classOf.end() ? -1 : it->second;
  };
  auto cls = [&](int i) -> OntologyClass& { return m_onto.m_classes[static_cast<size_t>(i)]; };
  auto setDisjoint = [&](int a, int b) {
    if (a == b) return;
    addUnique(cls(a).disjoints, b);
    addUnique(cls(b).disjoints, a);
  };
  const auto& triples = m_graph.triples();
  for (size_t k = 0; k < triples.size(); ++k) {
    const RdfTriple t = triples[k];  // copy: classFor() may grow nothing in the graph, but keep it simple
    if (t.p == I.subClassOf || t.p == I.equivalentClass) {
      const bool equivalent = t.p == I.equivalentClass;
      const char* axiom = equivalent ? "equivalent class" : "superclass";
      if (!m_graph.isIri(t.s)) {
        note(OntologyNote::Kind::Unsupported, "", std::string("a general class axiom (anonymous ") + axiom + " subject) is not used", t);
        continue;
      }
      if (t.s == I.thing || t.o == I.thing) continue;
      const int sub = classFor(t.s, t);
      if (m_graph.isIri(t.o)) {
        if (t.o == I.nothing) {
          note(OntologyNote::Kind::Warning, cls(sub).label, std::string("is declared ") + axiom + " of owl:Nothing: it can have no members", t);
          continue;
        }
        const int super = classFor(t.o, t);
        if (equivalent) {
          addUnique(cls(sub).equivalents, super);
          addUnique(cls(super).equivalents, sub);
        } else if (sub != super) {
          addUnique(cls(sub).parents, super);
        }
        continue;
      }
      // C ⊑ A ⊓ R (and C ≡ A ⊓ R) make C a subclass of every named conjunct A, whatever R is.
      TermId conjunction = kNoTerm;
      for (TermId head : m_graph.objects(t.o, I.intersectionOf)) conjunction = head;
      if (const std::vector<TermId>* items = conjunction != kNoTerm ? m_graph.list(conjunction) : nullptr) {
        for (TermId item : *items) {
          if (m_graph.isIri(item) && item != I.thing) {
            addUnique(cls(sub).parents, classFor(item, t));
            continue;
          }
          std::string why;
          if (isRestriction(item)) {
            addRestriction(sub, item, t, axiom);
            continue;
          }
          auto part = parseExpr(item, t, why);
          note(OntologyNote::Kind::Unsupported, cls(sub).label,
               std::string(axiom) + " conjunct " + (part ? "\"" + m_onto.describe(*part) + "\"" : why) +
                   " adds nothing to the named hierarchy",
               t);
        }
        continue;
      }
      if (isRestriction(t.o)) {
        // C ⊑ R; of C ≡ R, the ⊑ direction only (C's members satisfy R).
        addRestriction(sub, t.o, t, axiom);
        continue;
      }
      std::string why;
      auto e = parseExpr(t.o, t, why);
      if (!e) {
        note(OntologyNote::Kind::Unsupported, cls(sub).label, std::string(axiom) + " " + why + " is not used (not a named class)", t);
        continue;
      }
      const ClassExpression ex = m_onto.m_exprs[static_cast<size_t>(*e)];
      if (equivalent && ex.kind == ClassExpression::Kind::Union) {
        // C ≡ A ⊔ B makes every named disjunct a subclass of C.
        for (ExprId op : ex.operands)
          if (m_onto.m_exprs[static_cast<size_t>(op)].kind == ClassExpression::Kind::Named)
            addUnique(cls(m_onto.m_exprs[static_cast<size_t>(op)].cls).parents, sub);
      } else {
        note(OntologyNote::Kind::Unsupported, cls(sub).label,
             std::string(axiom) + " \"" + m_onto.describe(*e) + "\" adds nothing to the named hierarchy", t);
      }
    } else if (t.p == I.disjointWith) {
      const int a = namedClass(t.s), b = namedClass(t.o);
      if (a >= 0 && b >= 0) setDisjoint(a, b);
      else note(OntologyNote::Kind::Unsupported, entityName(t.s), "disjointness with an anonymous class expression is not used", t);
    } else if (t.p == I.members && hasType(t.s, I.allDisjointClasses)) {
      const std::vector<TermId>* items = m_graph.list(t.o);
      if (!items) {
        note(OntologyNote::Kind::Warning, "", "owl:AllDisjointClasses with a malformed member list is ignored", t);
        continue;
      }
      std::vector<int> named;
      for (TermId item : *items) {
        const int c = namedClass(item);
        if (c >= 0) named.push_back(c);
        else note(OntologyNote::Kind::Unsupported, "", "an anonymous member of owl:AllDisjointClasses is not used", t);
      }
      for (size_t i = 0; i < named.size(); ++i)
        for (size_t j = i + 1; j < named.size(); ++j) setDisjoint(named[i], named[j]);
    } else if (t.p == I.disjointUnionOf && m_graph.isIri(t.s)) {
      const int whole = classFor(t.s, t);
      const std::vector<TermId>* items = m_graph.list(t.o);
      if (!items) continue;
      std::vector<int> parts;
      for (TermId item : *items)
        if (m_graph.isIri(item)) parts.push_back(classFor(item, t));
      for (size_t i = 0; i < parts.size(); ++i) {
        addUnique(cls(parts[i]).parents, whole);
        for (size_t j = i + 1; j < parts.size(); ++j) setDisjoint(parts[i], parts[j]);
      }
    }
  }
}

void OntologyBuilder::readPropertyAxioms() {
  const Iris& I = *m_iri;
  auto prop = [&](int i) -> ObjectProperty& { return m_onto.m_properties[static_cast<size_t>(i)]; };
  const std::pair<TermId, Characteristic> characteristicTypes[] = {
      {I.functional, Characteristic::Functional}, {I.inverseFunctional, Characteristic::InverseFunctional},
      {I.transitive, Characteristic::Transitive}, {I.symmetric, Characteristic::Symmetric},
      {I.asymmetric, Characteristic::Asymmetric}, {I.reflexive, Characteristic::Reflexive},
      {I.irreflexive, Characteristic::Irreflexive}};
  std::vector<std::pair<int, RdfTriple>> chains;
  const auto& triples = m_graph.triples();
  // [owl:inverseOf p] where it is read: a restriction's property, a step of a property chain.
  std::set<TermId> readInverses;
  for (const RdfTriple& t : triples) {
    if (t.p == I.onProperty && m_graph.isBlank(t.o)) readInverses.insert(t.o);
    if (t.p == I.propertyChain)
      if (const std::vector<TermId>* items = m_graph.list(t.o))
        for (TermId item : *items)
          if (m_graph.isBlank(item)) readInverses.insert(item);
  }
  for (size_t k = 0; k < triples.size(); ++k) {
    const RdfTriple t = triples[k];
    auto sit = m_propertyOf.find(t.s);
    if (sit == m_propertyOf.end()) {
      // [owl:inverseOf p] used inline as a property expression: anonymous, not a predicate.
      if (t.p == I.inverseOf && m_graph.isBlank(t.s) && !readInverses.count(t.s))
        note(OntologyNote::Kind::Unsupported, entityName(t.o), "an anonymous inverse property expression is not used", t);
      continue;
    }
    const int p = sit->second;
    if (t.p == I.type) {
      for (auto [type, c] : characteristicTypes)
        if (t.o == type && type != kNoTerm) prop(p).characteristics |= static_cast<uint8_t>(c);
    } else if (t.p == I.inverseOf) {
      const int q = propertyFor(t.o);
      if (q < 0) {
        note(OntologyNote::Kind::Warning, prop(p).label,
             "owl:inverseOf names <" + m_graph.term(t.o).value + ">, which is not a declared object property; ignored", t);
        continue;
      }
      addUnique(prop(p).inverses, q);
      addUnique(prop(q).inverses, p);
    } else if (t.p == I.subPropertyOf || t.p == I.equivalentProperty) {
      if (t.o == I.topObjectProperty) continue;
      const int q = propertyFor(t.o);
      if (q < 0) {
        note(OntologyNote::Kind::Warning, prop(p).label,
             "is a subproperty of <" + m_graph.term(t.o).value + ">, which is not a declared object property; ignored", t);
        continue;
      }
      if (q != p) addUnique(prop(p).superProperties, q);
      if (t.p == I.equivalentProperty && q != p) addUnique(prop(q).superProperties, p);
    } else if (t.p == I.domain || t.p == I.range) {
      const bool isDomain = t.p == I.domain;
      std::string why;
      auto e = parseExpr(t.o, t, why);
      if (!e) {
        note(OntologyNote::Kind::Unsupported, prop(p).label,
             std::string(isDomain ? "domain " : "range ") + why + " is unsupported: treated as no restriction for this axiom", t);
        continue;
      }
      (isDomain ? prop(p).declaredDomains : prop(p).declaredRanges).push_back(*e);
    } else if (t.p == I.propertyChain) {
      chains.push_back({p, t});
    }
  }
  // Chains once every inverse is known: an inverse step [owl:inverseOf q] reads as q's named inverse.
  for (const auto& [p, t] : chains) {
    const std::vector<TermId>* items = m_graph.list(t.o);
    if (!items || items->size() < 2) {
      note(OntologyNote::Kind::Unsupported, prop(p).label, "owl:propertyChainAxiom that is not a list of two or more properties is not used", t);
      continue;
    }
    std::vector<int> steps;
    std::string why;
    for (TermId item : *items) {
      if (m_graph.isBlank(item)) {
        const std::vector<TermId> of = m_graph.objects(item, I.inverseOf);
        const int q = of.empty() ? -1 : propertyFor(of.front());
        if (q < 0) {
          why = "a step that is neither a named object property nor [owl:inverseOf p]";
          break;
        }
        if (prop(q).has(Characteristic::Symmetric)) {  // its own inverse
          steps.push_back(q);
          continue;
        }
        if (prop(q).inverses.empty()) {
          why = "the step inverse(" + prop(q).label + "), and " + prop(q).label + " has no named inverse";
          break;
        }
        steps.push_back(prop(q).inverses.front());
        continue;
      }
      const int q = propertyFor(item);
      if (q < 0) {
        why = "the step " + entityName(item) + ", which is not an object property";
        break;
      }
      steps.push_back(q);
    }
    if (!why.empty()) {
      note(OntologyNote::Kind::Unsupported, prop(p).label, "owl:propertyChainAxiom with " + why + " is not used", t);
      continue;
    }
    if (std::find(prop(p).chains.begin(), prop(p).chains.end(), steps) == prop(p).chains.end()) prop(p).chains.push_back(std::move(steps));
  }
}

void OntologyBuilder::warnSharedLabels() {
  auto check = [&](const auto& entities, const char* what) {
    std::map<std::string, std::vector<size_t>> byKey;
    for (size_t i = 0; i < entities.size(); ++i) {
      if constexpr (std::is_same_v<std::decay_t<decltype(entities[i])>, OntologyClass>)
        if (!entities[i].declared) continue;
      std::set<std::string> keys;
      for (const std::string& l : entities[i].labels) keys.insert(matchKey(l));
      if (keys.empty()) keys.insert(matchKey(entities[i].label));
      for (const std::string& k : keys) byKey[k].push_back(i);
    }
    for (const auto& [key, ids] : byKey) {
      if (ids.size() < 2) continue;
      std::vector<std::string> names;
      for (size_t i : ids) names.push_back("<" + entities[i].iri + ">");
      RdfTriple where;
      where.file = entities[ids[1]].file;
      where.line = entities[ids[1]].line;
      note(OntologyNote::Kind::Warning, entities[ids[0]].label,
           std::string(what) + " " + join(names, " and ") + " share the label \"" + entities[ids[0]].label +
               "\": a dataset name matching it is ambiguous and will be reported, not guessed",
           where);
    }
  };
  check(m_onto.m_classes, "classes");
  check(m_onto.m_properties, "properties");
}

}  // namespace ogsgg
