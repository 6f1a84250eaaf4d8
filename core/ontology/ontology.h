#pragma once
// Ontology: what OG-SGG reads from an OWL 2 file (DESIGN.md "Ontology"): named classes with labels,
// the class hierarchy, equivalence and disjointness, object properties with their seven
// characteristics, inverses, subproperties, and domain/range class expressions, including those
// derived through inverse and subproperty axioms. Anything else is listed in report(), never dropped
// silently.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/ontology/class_expression.h"
#include "core/ontology/rdf_graph.h"
#include "core/util/result.h"

namespace ogsgg {

enum class Characteristic : uint8_t {
  Functional = 1 << 0,
  InverseFunctional = 1 << 1,
  Transitive = 1 << 2,
  Symmetric = 1 << 3,
  Asymmetric = 1 << 4,
  Reflexive = 1 << 5,
  Irreflexive = 1 << 6,
};
inline constexpr Characteristic kAllCharacteristics[] = {
    Characteristic::Functional, Characteristic::InverseFunctional, Characteristic::Transitive, Characteristic::Symmetric,
    Characteristic::Asymmetric, Characteristic::Reflexive,        Characteristic::Irreflexive};
const char* characteristicName(Characteristic c);

/** A restriction a class states on its members (`C rdfs:subClassOf R`, or R a conjunct of C's superclass or
 *  equivalent-class intersection): DESIGN.md "Class-local restrictions and property chains". */
struct ClassRestriction {
  enum class Kind { All, Some, HasValue, Max, Min, Exactly };
  Kind kind = Kind::All;
  int property = -1;     // the named object property of owl:onProperty
  bool inverse = false;  // owl:onProperty [owl:inverseOf p]: p read backwards
  int cardinality = -1;  // Max, Min, Exactly
  ExprId filler = -1;    // All, Some, and qualified cardinalities (owl:onClass); -1: none (unqualified, HasValue)
  std::string value;     // HasValue: the individual's IRI
  std::string file;
  int line = 0;
};
const char* restrictionKindName(ClassRestriction::Kind kind);
/** ∃, ≥ n (n ≥ 1), = n (n ≥ 1) and owl:hasValue: relations a member is expected to have; they never prune. */
bool isExpectedRelation(const ClassRestriction& r);
/** What a restriction does under Semantics::Restrictions: "prunes" (∀, ≤ 0, = 0), "at most one" (≤ 1), "at most one,
 *  expected" (= 1), "expected" (∃, ≥ n, = n for n > 1, hasValue), "listed" (nothing: ≤ n for n > 1, ≥ 0). */
const char* restrictionUseName(const ClassRestriction& r);

/** Which axioms prune and reason: the paper's (domain/range, the characteristics, inverses, sub-properties), or
 *  those and the class restrictions and property chains of DESIGN.md "Class-local restrictions and property chains". */
enum class Semantics { Paper, Restrictions };
const char* semanticsName(Semantics s);
Result<Semantics> parseSemantics(const std::string& name);

/** A restriction that prunes, read as a rule on triplets q(s, o): ∀ and ≤ 0 (Values), ≤ 1 and = 1 (AtMostOne).
 *  The anchor is the end that is a member of the stating class: the subject for the `forward` predicates (q ⊑ the
 *  restricted property), the object for the `backward` ones (q ⊑ its inverse). */
struct RestrictionRule {
  enum class Kind { Values, AtMostOne };
  Kind kind = Kind::Values;
  int cls = -1;                    // the class stating the restriction
  int restriction = -1;            // its index in that class's restrictions
  std::vector<uint64_t> forward;   // bit q: q(s, o) implies the restricted property from s to o
  std::vector<uint64_t> backward;  // bit q: q(s, o) implies it from o to s
  ExprId filler = -1;              // Values: the other end must satisfy it (-1: nothing may); AtMostOne: only ends satisfying it count (-1: all)
  bool negated = false;            // Values from ≤ 0 p.D: the other end must not satisfy the filler
  static bool has(const std::vector<uint64_t>& bits, int q) {
    return static_cast<size_t>(q >> 6) < bits.size() && ((bits[static_cast<size_t>(q) >> 6] >> (q & 63)) & 1u);
  }
};

struct OntologyClass {
  std::string iri;
  std::string label;                // display label: untagged or English rdfs:label, else any, else the IRI fragment
  std::vector<std::string> labels;  // every rdfs:label, for matching
  std::vector<int> parents;         // direct named superclasses (subClassOf, and named conjuncts of superclass expressions)
  std::vector<int> equivalents;     // named classes declared equivalent (both directions)
  std::vector<int> disjoints;       // declared disjoint (both directions)
  std::vector<ClassRestriction> restrictions;  // its own (see Ontology::restrictionsOf for the inherited ones)
  bool declared = true;             // false: used in an axiom but never declared as a class
  int file = 0;                     // file of its declaration (the main file, 0, if it declares it)
  int line = 0;
};

/** One domain or range restriction that applies to a property, and where it comes from. */
struct AxiomSource {
  ExprId expr = -1;
  int fromProperty = -1;  // the property whose axiom it is
  bool fromRange = false; // it was that property's range (true) or domain (false)
  std::string via;        // "" when declared on the property itself; else e.g. "inverse of on top of"
};

struct ObjectProperty {
  std::string iri;
  std::string label;
  std::vector<std::string> labels;
  uint8_t characteristics = 0;
  std::vector<int> inverses;          // both directions, whichever side declared it
  std::vector<int> superProperties;   // direct, owl:topObjectProperty excluded
  std::vector<std::vector<int>> chains;  // owl:propertyChainAxiom: q1 ∘ … ∘ qn ⊑ this (inverse steps read as the named inverse)
  std::vector<ExprId> declaredDomains;
  std::vector<ExprId> declaredRanges;
  std::vector<AxiomSource> domains;   // effective: intersection of all of them
  std::vector<AxiomSource> ranges;
  int file = 0;
  int line = 0;

  bool has(Characteristic c) const { return characteristics & static_cast<uint8_t>(c); }
};

/** Something in the file the engine could not use as written, or a likely mistake. */
struct OntologyNote {
  enum class Kind { Unsupported, Warning };
  Kind kind = Kind::Warning;
  std::string entity;   // label of the class or property it affects ("" for the file as a whole)
  std::string message;
  std::string file;
  int line = 0;
  std::string text() const;
};

enum class ImportMode { Follow, None };

struct OntologyLoadOptions {
  RdfParseOptions rdf;  // syntax and base IRI of the main file; imported files are detected and based on their own
  ImportMode imports = ImportMode::Follow;
  std::vector<std::string> importPaths;  // searched after the importing file's folder (see import_resolver.h)
  bool strictImports = false;            // an unresolved import is an error instead of a warning
  bool useEnvironment = true;            // also read OGSGG_IMPORT_PATH and ROS_PACKAGE_PATH
};

/** One owl:imports edge of the import tree (the first record is the main file itself). */
struct ImportRecord {
  enum class Status { Main, Loaded, AlreadyLoaded, Unresolved, NotFollowed };
  std::string iri;                    // the import IRI (for the main file: its owl:Ontology IRI)
  int parent = -1;                    // index of the importing record
  Status status = Status::Main;
  std::string path;                   // resolved file
  std::string how;                    // how it was resolved
  std::vector<std::string> searched;  // where it looked, when unresolved
  int file = -1;                      // index into Ontology::files() once loaded
};
const char* importStatusName(ImportRecord::Status status);

/** Result of matching a dataset name to an ontology entity. */
struct NameMatch {
  int index = -1;                      // -1: no match or ambiguous
  std::vector<int> candidates;         // more than one: ambiguous
  bool ok() const { return index >= 0; }
};

class Ontology {
 public:
  static Result<Ontology> load(const std::string& path, const OntologyLoadOptions& options = {});
  /** Builds from an already parsed graph; `name` stands for it in messages. */
  static Result<Ontology> fromGraph(const RdfGraph& graph);

  const std::string& iri() const { return m_iri; }
  const std::vector<std::string>& files() const { return m_files; }
  const std::vector<OntologyClass>& classes() const { return m_classes; }
  const std::vector<ObjectProperty>& properties() const { return m_properties; }
  const OntologyClass& cls(int i) const { return m_classes.at(static_cast<size_t>(i)); }
  /** The restrictions on class c's members: its own and every superclass's (equivalents included), each with the
   *  class that states it, own first. */
  std::vector<std::pair<int, const ClassRestriction*>> restrictionsOf(int c) const;
  /** "∀ hasPart.handle", "≤ 1 hasPart", "∃ inverse(isOn).table" with labels. */
  std::string describe(const ClassRestriction& r) const;
  /** The restrictions that prune (∀, ≤ 0, ≤ 1, = 0, = 1), as rules over the predicates they reach. */
  const std::vector<RestrictionRule>& restrictionRules() const { return m_rules; }
  const ClassRestriction& restrictionOf(const RestrictionRule& rule) const {
    return cls(rule.cls).restrictions.at(static_cast<size_t>(rule.restriction));
  }
  /** Values: may the other end of a triplet be of class c? AtMostOne: does an other end of class c count? */
  bool ruleAdmits(const RestrictionRule& rule, int c) const;
  /** "∀ hasPart.handle on drawer (kitchen.owl:12)". */
  std::string describe(const RestrictionRule& rule) const;
  /** "q1 ∘ q2 ⊑ p" of p's chain k. */
  std::string describeChain(int p, size_t k) const;
  const ObjectProperty& property(int i) const { return m_properties.at(static_cast<size_t>(i)); }
  int classCount() const { return static_cast<int>(m_classes.size()); }
  int propertyCount() const { return static_cast<int>(m_properties.size()); }
  const ClassExpression& expr(ExprId id) const { return m_exprs.at(static_cast<size_t>(id)); }
  const std::vector<OntologyNote>& report() const { return m_report; }
  /** The import tree in load order; empty when built from a graph directly. */
  const std::vector<ImportRecord>& imports() const { return m_imports; }

  std::optional<int> classByIri(const std::string& iri) const;
  std::optional<int> propertyByIri(const std::string& iri) const;
  /** Label matching rule of DESIGN.md: any rdfs:label (else the IRI fragment), by matchKey(). */
  NameMatch matchClass(const std::string& name) const;
  NameMatch matchProperty(const std::string& name) const;
  /** The same matches for many names, each entity's label keys computed once. */
  std::vector<NameMatch> matchClasses(const std::vector<std::string>& names) const;
  std::vector<NameMatch> matchProperties(const std::vector<std::string>& names) const;

  /** Reflexive, transitive subclass test (equivalent classes count both ways). */
  bool isSubClassOf(int sub, int super) const;
  /** Named classes with no strict subclass (equivalent classes do not count). */
  std::vector<int> leafClasses() const;
  /** Declared classes of every loaded file, in the ontology's order. */
  std::vector<int> declaredClasses() const;
  /** Declared classes of the main file (all of declaredClasses() when nothing was imported). */
  std::vector<int> ownClasses() const;
  /** True if some superclass of a is declared disjoint with some superclass of b. */
  bool areDisjoint(int a, int b) const;
  /** Pairs of disjoint superclasses of c: a class below both is unsatisfiable. */
  std::optional<std::pair<int, int>> incoherence(int c) const;

  /** Closed-world test of DESIGN.md: does class c satisfy expression e? */
  bool satisfies(int c, ExprId e) const;
  bool satisfiesAll(int c, const std::vector<AxiomSource>& axioms) const;
  /** Manchester-like text of an expression with labels: "appliance or counter or table". */
  std::string describe(ExprId e) const;
  /** Text of the intersection of axioms; "anything" when empty. */
  std::string describe(const std::vector<AxiomSource>& axioms) const;
  /** Direct, named superclass path from a root to c, by labels ("furniture > chair"). */
  std::string hierarchyPath(int c) const;

 private:
  friend class OntologyBuilder;
  friend class OntologyLoader;
  void finish();

  std::string m_iri;
  std::vector<std::string> m_files;
  std::vector<OntologyClass> m_classes;
  std::vector<ObjectProperty> m_properties;
  std::vector<ClassExpression> m_exprs;
  std::vector<OntologyNote> m_report;
  std::vector<ImportRecord> m_imports;
  // Per class, its ancestors (itself included) as a sorted list, or as a bitset over the classes where that is
  // smaller: a tree of 60,000 classes takes a few ancestors a class, not 450 MB of bits.
  std::vector<std::vector<int>> m_ancestorList;
  std::vector<std::vector<uint64_t>> m_ancestorBits;
  std::vector<RestrictionRule> m_rules;
  void buildRestrictionRules();
};

}  // namespace ogsgg
