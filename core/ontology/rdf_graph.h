#pragma once
// RdfGraph: the triples of one or more RDF files (RDF/XML, Turtle, N-Triples) parsed with Raptor2,
// with terms interned, a subject index, and RDF lists (rdf:first/rdf:rest) resolved after parsing.
// Parsing is strictly local: Raptor's network access and external XML entities are switched off.

#include <array>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "core/util/result.h"

namespace ogsgg {

enum class RdfSyntax { Auto, RdfXml, Turtle, NTriples };
const char* rdfSyntaxName(RdfSyntax syntax);

struct RdfTerm {
  enum class Kind { Iri, Blank, Literal };
  Kind kind = Kind::Iri;
  std::string value;     // IRI, blank node id (made unique per file) or literal text
  std::string language;  // literals only
  std::string datatype;  // literals only
};

using TermId = int;
inline constexpr TermId kNoTerm = -1;

struct RdfTriple {
  TermId s = kNoTerm, p = kNoTerm, o = kNoTerm;
  int file = 0;  // index into RdfGraph::files()
  int line = 0;  // 0 when the parser did not know
};

struct RdfDiagnostic {
  std::string file;
  int line = 0;
  std::string message;
};

struct RdfParseOptions {
  RdfSyntax syntax = RdfSyntax::Auto;
  /** Base IRI for relative IRIs. Empty: the file's absolute file:// IRI, passed to Raptor explicitly. */
  std::string baseIri;
};

class RdfGraph {
 public:
  /** Parses one file into a new graph. */
  static Result<RdfGraph> parseFile(const std::string& path, const RdfParseOptions& options = {});

  /** Adds a file's triples; on any parse error the graph is left exactly as it was. */
  Status addFile(const std::string& path, const RdfParseOptions& options = {});
  /** Adds triples from text; `name` stands for the file in messages. Syntax Auto sniffs the content. */
  Status addText(std::string_view text, const std::string& name, const RdfParseOptions& options = {});

  /** Removes every triple (s, p, o) of the three IRIs given, each (s, p, o) a triple of IRIs; how many went. */
  size_t removeIriTriples(const std::vector<std::array<std::string, 3>>& triples);

  /** Syntax chosen for a file: by extension (.ttl, .nt), else by content. */
  static RdfSyntax detectSyntax(const std::string& path, std::string_view content);
  /** Whether the first bytes of a file read like RDF/XML, Turtle or N-Triples (a bounded look, for
   *  files that are not named like ontologies: a file that fails it is never parsed or quoted). */
  static bool looksLikeRdf(std::string_view firstBytes);
  /** The owl:Ontology IRIs and owl:versionIRIs a file declares in its first `maxBytes` (where every
   *  tool writes its header), without parsing the file whole; empty if it is not readable RDF there. */
  static std::vector<std::string> sniffOntologyIris(const std::string& path, size_t maxBytes = 256 * 1024);
  /** Deepest element nesting RDF/XML may have (real ontologies nest a few dozen levels; Raptor's
   *  base-URI lookup is quadratic in the depth). */
  static constexpr int kMaxXmlDepth = 1000;

  const std::vector<RdfTriple>& triples() const { return m_triples; }
  const RdfTerm& term(TermId id) const { return m_terms.at(static_cast<size_t>(id)); }
  /** Id of an IRI term, or kNoTerm if the graph never mentions it. */
  TermId findIri(std::string_view iri) const;
  bool isIri(TermId id) const { return id >= 0 && term(id).kind == RdfTerm::Kind::Iri; }
  bool isBlank(TermId id) const { return id >= 0 && term(id).kind == RdfTerm::Kind::Blank; }

  /** Indices into triples() of the triples whose subject is s. */
  const std::vector<int>& triplesAbout(TermId s) const;
  /** Objects of (s, p, ?). */
  std::vector<TermId> objects(TermId s, TermId p) const;

  /** Items of the RDF list whose head is `head` (rdf:nil gives an empty list); nullptr if it is not a well-formed list. */
  const std::vector<TermId>* list(TermId head) const;

  const std::vector<std::string>& files() const { return m_files; }
  /** Malformed lists and Raptor warnings: things worth telling, not worth failing. */
  std::vector<RdfDiagnostic> warnings() const;

 private:
  TermId intern(RdfTerm term);
  void rebuildIndex();

  std::vector<RdfTerm> m_terms;
  std::unordered_map<std::string, TermId> m_termIndex;
  std::vector<RdfTriple> m_triples;
  std::unordered_map<TermId, std::vector<int>> m_bySubject;
  std::unordered_map<TermId, std::vector<TermId>> m_lists;
  std::vector<std::string> m_files;
  std::vector<RdfDiagnostic> m_parseWarnings;
  std::vector<RdfDiagnostic> m_listWarnings;  // recomputed with the lists
};

namespace vocab {
inline constexpr std::string_view kRdf = "http://www.w3.org/1999/02/22-rdf-syntax-ns#";
inline constexpr std::string_view kRdfs = "http://www.w3.org/2000/01/rdf-schema#";
inline constexpr std::string_view kOwl = "http://www.w3.org/2002/07/owl#";
}  // namespace vocab

}  // namespace ogsgg
