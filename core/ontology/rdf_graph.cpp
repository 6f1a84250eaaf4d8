#include "core/ontology/rdf_graph.h"

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <set>
#include <unordered_set>

#include <raptor2.h>

#include "core/util/text.h"

namespace ogsgg {
namespace {

// One parse: Raptor delivers statements and messages here. Nothing reaches the graph until the
// whole input parsed without error.
struct ParseState {
  struct Raw {
    RdfTerm s, p, o;
    int line = 0;
  };
  std::vector<Raw> triples;
  std::vector<RdfDiagnostic> warnings;
  std::string firstError;
  int firstErrorLine = 0;
  std::string file;
  std::string blankPrefix;
  raptor_parser* parser = nullptr;
};

RdfTerm convertTerm(const raptor_term* t, const std::string& blankPrefix) {
  RdfTerm out;
  switch (t->type) {
    case RAPTOR_TERM_TYPE_URI:
      out.kind = RdfTerm::Kind::Iri;
      out.value = reinterpret_cast<const char*>(raptor_uri_as_string(t->value.uri));
      break;
    case RAPTOR_TERM_TYPE_BLANK:
      out.kind = RdfTerm::Kind::Blank;
      out.value = blankPrefix + reinterpret_cast<const char*>(t->value.blank.string);
      break;
    case RAPTOR_TERM_TYPE_LITERAL:
      out.kind = RdfTerm::Kind::Literal;
      out.value = reinterpret_cast<const char*>(t->value.literal.string);
      if (t->value.literal.language) out.language = reinterpret_cast<const char*>(t->value.literal.language);
      if (t->value.literal.datatype)
        out.datatype = reinterpret_cast<const char*>(raptor_uri_as_string(t->value.literal.datatype));
      break;
    default:
      break;
  }
  return out;
}

void onStatement(void* user, raptor_statement* st) {
  auto* state = static_cast<ParseState*>(user);
  ParseState::Raw raw;
  raw.s = convertTerm(st->subject, state->blankPrefix);
  raw.p = convertTerm(st->predicate, state->blankPrefix);
  raw.o = convertTerm(st->object, state->blankPrefix);
  if (raptor_locator* loc = raptor_parser_get_locator(state->parser)) raw.line = std::max(0, loc->line);
  state->triples.push_back(std::move(raw));
}

void onLog(void* user, raptor_log_message* message) {
  auto* state = static_cast<ParseState*>(user);
  int line = message->locator ? message->locator->line : 0;
  if (line <= 0 && state->parser)  // some parsers leave the message's locator empty: ask the parser
    if (raptor_locator* loc = raptor_parser_get_locator(state->parser)) line = loc->line;
  line = std::max(0, line);
  const std::string text = message->text ? message->text : "unknown parser error";
  if (message->level >= RAPTOR_LOG_LEVEL_ERROR) {
    if (state->firstError.empty()) {
      state->firstError = text;
      state->firstErrorLine = line;
    }
  } else if (message->level >= RAPTOR_LOG_LEVEL_WARN) {
    state->warnings.push_back({state->file, line, text});
  }
}

const char* raptorParserName(RdfSyntax syntax) {
  switch (syntax) {
    case RdfSyntax::RdfXml: return "rdfxml";
    case RdfSyntax::Turtle: return "turtle";
    case RdfSyntax::NTriples: return "ntriples";
    case RdfSyntax::Auto: break;
  }
  return "guess";
}

// The interning key: kind, then for literals the language tag and datatype IRI (neither can hold
// U+001F), then the value last, so no two different terms share a key whatever their text holds.
std::string termKey(const RdfTerm& t) {
  std::string key(1, static_cast<char>('0' + static_cast<int>(t.kind)));
  if (t.kind == RdfTerm::Kind::Literal) {
    key += t.language;
    key += '\x1f';
    key += t.datatype;
    key += '\x1f';
  }
  key += t.value;
  return key;
}

// Raptor names the blank nodes it makes itself genid1, genid2, ... by default: the very labels
// OWLAPI writes as rdf:nodeID="genid1", so a document's own node and an anonymous one became one
// node. Generated nodes get a name that starts with '!', which no syntax allows in a label
// (RDF/XML nodeIDs are XML names, Turtle and N-Triples labels PN_CHARS); a document's own labels
// pass through unchanged.
unsigned char* generateBlankId(void* user, unsigned char* userLabel) {
  if (userLabel) return userLabel;
  auto* counter = static_cast<long*>(user);
  const std::string id = "!" + std::to_string(++*counter);
  auto* out = static_cast<unsigned char*>(raptor_alloc_memory(id.size() + 1));
  if (out) std::memcpy(out, id.c_str(), id.size() + 1);
  return out;
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

// Deepest element nesting of an XML text, by a scan that skips comments, CDATA, processing
// instructions, the DOCTYPE (with its internal subset) and quoted attribute values. Stops early once
// `limit` is passed.
int xmlDepth(std::string_view x, int limit) {
  int depth = 0, deepest = 0;
  size_t i = 0;
  auto skipPast = [&](std::string_view end) {
    const size_t at = x.find(end, i);
    i = at == std::string_view::npos ? x.size() : at + end.size();
  };
  while (i < x.size()) {
    if (x[i] != '<') {
      ++i;
      continue;
    }
    if (x.substr(i, 4) == "<!--") { i += 4; skipPast("-->"); continue; }
    if (x.substr(i, 9) == "<![CDATA[") { i += 9; skipPast("]]>"); continue; }
    if (x.substr(i, 2) == "<?") { i += 2; skipPast("?>"); continue; }
    if (x.substr(i, 2) == "<!") {  // DOCTYPE: may hold an internal subset [ ... ]
      int bracket = 0;
      for (i += 2; i < x.size(); ++i) {
        if (x[i] == '[') ++bracket;
        else if (x[i] == ']') --bracket;
        else if (x[i] == '>' && bracket <= 0) { ++i; break; }
      }
      continue;
    }
    const bool closing = i + 1 < x.size() && x[i + 1] == '/';
    // To the end of the tag, past quoted values.
    char quote = 0;
    size_t j = i + 1;
    for (; j < x.size(); ++j) {
      if (quote) { if (x[j] == quote) quote = 0; }
      else if (x[j] == '"' || x[j] == '\'') quote = x[j];
      else if (x[j] == '>') break;
    }
    const bool selfClosing = j < x.size() && j > i && x[j - 1] == '/';
    if (closing) --depth;
    else if (!selfClosing && ++depth > deepest) deepest = depth;
    if (deepest > limit) return deepest;
    i = j + 1;
  }
  return deepest;
}

}  // namespace

const char* rdfSyntaxName(RdfSyntax syntax) {
  switch (syntax) {
    case RdfSyntax::RdfXml: return "RDF/XML";
    case RdfSyntax::Turtle: return "Turtle";
    case RdfSyntax::NTriples: return "N-Triples";
    case RdfSyntax::Auto: break;
  }
  return "auto";
}

RdfSyntax RdfGraph::detectSyntax(const std::string& path, std::string_view content) {
  const std::string ext = lowerExtension(path);
  if (ext == ".ttl") return RdfSyntax::Turtle;
  if (ext == ".nt") return RdfSyntax::NTriples;
  // .owl and .rdf files may hold RDF/XML or Turtle (Protégé saves either under .owl): look inside.
  size_t i = 0;
  if (content.size() >= 3 && content.substr(0, 3) == "\xEF\xBB\xBF") i = 3;  // UTF-8 byte order mark
  while (i < content.size() && std::isspace(static_cast<unsigned char>(content[i]))) ++i;
  if (i < content.size() && content[i] == '<') {
    const std::string_view rest = content.substr(i, 512);
    if (rest.starts_with("<?xml") || rest.starts_with("<!") || rest.starts_with("<rdf:RDF") || rest.starts_with("<RDF"))
      return RdfSyntax::RdfXml;
  }
  if (ext == ".rdf" || ext == ".xml") return RdfSyntax::RdfXml;
  return RdfSyntax::Turtle;  // N-Triples is a subset of Turtle
}

bool RdfGraph::looksLikeRdf(std::string_view b) {
  size_t i = 0;
  if (b.substr(0, 3) == "\xEF\xBB\xBF") i = 3;
  while (i < b.size()) {  // whitespace and Turtle comments
    if (std::isspace(static_cast<unsigned char>(b[i]))) ++i;
    else if (b[i] == '#') { while (i < b.size() && b[i] != '\n') ++i; }
    else break;
  }
  if (i >= b.size()) return false;
  if (b[i] == '<' || b[i] == '@' || b.substr(i, 2) == "_:" || b[i] == '[') return true;
  std::string word(b.substr(i, 6));
  std::transform(word.begin(), word.end(), word.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  return word.starts_with("PREFIX") || word.starts_with("BASE");
}

namespace {

struct Sniff {
  std::vector<std::string> iris;
};

void onSniffStatement(void* user, raptor_statement* st) {
  auto* sniff = static_cast<Sniff*>(user);
  if (st->predicate->type != RAPTOR_TERM_TYPE_URI) return;
  const std::string p = reinterpret_cast<const char*>(raptor_uri_as_string(st->predicate->value.uri));
  const bool typed = p == std::string(vocab::kRdf) + "type" && st->object->type == RAPTOR_TERM_TYPE_URI &&
                     std::string(reinterpret_cast<const char*>(raptor_uri_as_string(st->object->value.uri))) == std::string(vocab::kOwl) + "Ontology";
  if (typed && st->subject->type == RAPTOR_TERM_TYPE_URI)
    sniff->iris.emplace_back(reinterpret_cast<const char*>(raptor_uri_as_string(st->subject->value.uri)));
  if (p == std::string(vocab::kOwl) + "versionIRI" && st->object->type == RAPTOR_TERM_TYPE_URI)
    sniff->iris.emplace_back(reinterpret_cast<const char*>(raptor_uri_as_string(st->object->value.uri)));
}

void ignoreLog(void*, raptor_log_message*) {}

}  // namespace

std::vector<std::string> RdfGraph::sniffOntologyIris(const std::string& path, size_t maxBytes) {
  const std::string head = readHead(path, maxBytes);  // empty unless a regular file
  if (!looksLikeRdf(head.substr(0, 4096))) return {};
  const RdfSyntax syntax = detectSyntax(path, head);
  if (syntax == RdfSyntax::RdfXml && xmlDepth(head, kMaxXmlDepth) > kMaxXmlDepth) return {};
  Sniff sniff;
  raptor_world* world = raptor_new_world();
  if (!world || raptor_world_open(world) != 0) {
    if (world) raptor_free_world(world);
    return {};
  }
  raptor_world_set_log_handler(world, nullptr, ignoreLog);
  if (raptor_parser* parser = raptor_new_parser(world, raptorParserName(syntax))) {
    raptor_parser_set_option(parser, RAPTOR_OPTION_NO_NET, nullptr, 1);
    raptor_parser_set_option(parser, RAPTOR_OPTION_NO_FILE, nullptr, 1);
    raptor_parser_set_option(parser, RAPTOR_OPTION_LOAD_EXTERNAL_ENTITIES, nullptr, 0);
    raptor_parser_set_statement_handler(parser, &sniff, onSniffStatement);
    const std::string base = "file://" + std::filesystem::absolute(path).lexically_normal().string();
    if (raptor_uri* baseUri = raptor_new_uri(world, reinterpret_cast<const unsigned char*>(base.c_str()))) {
      // A cut file ends mid-statement: the statements before the cut are delivered, the error at it is ignored.
      if (raptor_parser_parse_start(parser, baseUri) == 0)
        raptor_parser_parse_chunk(parser, reinterpret_cast<const unsigned char*>(head.data()), head.size(), 1);
      raptor_free_uri(baseUri);
    }
    raptor_free_parser(parser);
  }
  raptor_free_world(world);
  return sniff.iris;
}

Result<RdfGraph> RdfGraph::parseFile(const std::string& path, const RdfParseOptions& options) {
  RdfGraph graph;
  if (auto status = graph.addFile(path, options); !status) return status.error();
  return graph;
}

Status RdfGraph::addFile(const std::string& path, const RdfParseOptions& options) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) return makeFileError(path, "no such file");
  if (fs::is_directory(path, ec)) return makeFileError(path, "is a folder, not an RDF file");
  std::string content;
  if (!readTextFile(path, content)) return makeFileError(path, readProblem(path));
  RdfParseOptions opts = options;
  if (opts.baseIri.empty()) opts.baseIri = "file://" + fs::absolute(path).lexically_normal().string();
  if (opts.syntax == RdfSyntax::Auto) opts.syntax = detectSyntax(path, content);
  return addText(content, path, opts);
}

Status RdfGraph::addText(std::string_view text, const std::string& name, const RdfParseOptions& options) {
  if (trim(text).empty()) return makeFileError(name, "is empty: expected an RDF/XML, Turtle or N-Triples ontology");
  const RdfSyntax syntax = options.syntax == RdfSyntax::Auto ? detectSyntax(name, text) : options.syntax;
  const std::string probe(text.substr(0, 4096));
  if (syntax == RdfSyntax::RdfXml && xmlDepth(text, kMaxXmlDepth) > kMaxXmlDepth)
    return makeFileError(name, "nests XML elements more than " + std::to_string(kMaxXmlDepth) + " deep: refused (an ontology needs a few dozen levels)");
  if (syntax == RdfSyntax::RdfXml && probe.find("<Ontology") != std::string::npos &&
      probe.find("rdf:RDF") == std::string::npos)
    return makeFileError(name, "is OWL/XML, which is not supported: save it as RDF/XML or Turtle (Protégé: File > Save as)");

  ParseState state;
  state.file = name;
  state.blankPrefix = "f" + std::to_string(m_files.size()) + "_";

  raptor_world* world = raptor_new_world();
  if (!world || raptor_world_open(world) != 0) {
    if (world) raptor_free_world(world);
    return makeFileError(name, "cannot start the Raptor RDF library");
  }
  raptor_world_set_log_handler(world, &state, onLog);
  long generatedBlanks = 0;
  raptor_world_set_generate_bnodeid_handler(world, &generatedBlanks, generateBlankId);
  raptor_parser* parser = raptor_new_parser(world, raptorParserName(syntax));
  if (!parser) {
    raptor_free_world(world);
    return makeFileError(name, std::string("Raptor has no ") + rdfSyntaxName(syntax) + " parser");
  }
  state.parser = parser;
  raptor_parser_set_option(parser, RAPTOR_OPTION_NO_NET, nullptr, 1);
  raptor_parser_set_option(parser, RAPTOR_OPTION_NO_FILE, nullptr, 1);
  raptor_parser_set_option(parser, RAPTOR_OPTION_LOAD_EXTERNAL_ENTITIES, nullptr, 0);
  raptor_parser_set_statement_handler(parser, &state, onStatement);

  const std::string base = options.baseIri.empty() ? "urn:ogsgg:text:" + name : options.baseIri;
  raptor_uri* baseUri = raptor_new_uri(world, reinterpret_cast<const unsigned char*>(base.c_str()));
  int rc = baseUri ? raptor_parser_parse_start(parser, baseUri) : 1;
  if (rc == 0)
    rc = raptor_parser_parse_chunk(parser, reinterpret_cast<const unsigned char*>(text.data()), text.size(), 1);
  if (baseUri) raptor_free_uri(baseUri);
  raptor_free_parser(parser);
  raptor_free_world(world);

  if (rc != 0 || !state.firstError.empty()) {
    const std::string reason = state.firstError.empty() ? "the parser stopped without saying why" : state.firstError;
    return makeFileError(name, std::string("not valid ") + rdfSyntaxName(syntax) + ": " + reason, state.firstErrorLine);
  }

  const int fileIndex = static_cast<int>(m_files.size());
  m_files.push_back(name);
  m_triples.reserve(m_triples.size() + state.triples.size());
  for (auto& raw : state.triples) {
    RdfTriple t;
    t.s = intern(std::move(raw.s));
    t.p = intern(std::move(raw.p));
    t.o = intern(std::move(raw.o));
    t.file = fileIndex;
    t.line = raw.line;
    m_triples.push_back(t);
  }
  m_parseWarnings.insert(m_parseWarnings.end(), state.warnings.begin(), state.warnings.end());
  rebuildIndex();
  return okStatus();
}

TermId RdfGraph::intern(RdfTerm term) {
  std::string key = termKey(term);
  auto it = m_termIndex.find(key);
  if (it != m_termIndex.end()) return it->second;
  const TermId id = static_cast<TermId>(m_terms.size());
  m_terms.push_back(std::move(term));
  m_termIndex.emplace(std::move(key), id);
  return id;
}

TermId RdfGraph::findIri(std::string_view iri) const {
  std::string key(1, static_cast<char>('0' + static_cast<int>(RdfTerm::Kind::Iri)));
  key += iri;
  auto it = m_termIndex.find(key);
  return it == m_termIndex.end() ? kNoTerm : it->second;
}

const std::vector<int>& RdfGraph::triplesAbout(TermId s) const {
  static const std::vector<int> none;
  auto it = m_bySubject.find(s);
  return it == m_bySubject.end() ? none : it->second;
}

std::vector<TermId> RdfGraph::objects(TermId s, TermId p) const {
  std::vector<TermId> out;
  if (p == kNoTerm) return out;
  for (int i : triplesAbout(s))
    if (m_triples[static_cast<size_t>(i)].p == p) out.push_back(m_triples[static_cast<size_t>(i)].o);
  return out;
}

std::vector<RdfDiagnostic> RdfGraph::warnings() const {
  std::vector<RdfDiagnostic> all = m_parseWarnings;
  all.insert(all.end(), m_listWarnings.begin(), m_listWarnings.end());
  return all;
}

const std::vector<TermId>* RdfGraph::list(TermId head) const {
  auto it = m_lists.find(head);
  return it == m_lists.end() ? nullptr : &it->second;
}

// Lists are resolved only once every triple is in: Turtle writes a list's cells before the triple that
// uses it, and RDF/XML collections may be split across the file.
size_t RdfGraph::removeIriTriples(const std::vector<std::array<std::string, 3>>& triples) {
  std::set<std::array<TermId, 3>> gone;
  for (const auto& [s, p, o] : triples) {
    const TermId a = findIri(s), b = findIri(p), c = findIri(o);
    if (a != kNoTerm && b != kNoTerm && c != kNoTerm) gone.insert({a, b, c});
  }
  const size_t before = m_triples.size();
  m_triples.erase(std::remove_if(m_triples.begin(), m_triples.end(), [&](const RdfTriple& t) { return gone.count({t.s, t.p, t.o}) > 0; }),
                  m_triples.end());
  if (m_triples.size() != before) rebuildIndex();
  return before - m_triples.size();
}

void RdfGraph::rebuildIndex() {
  m_bySubject.clear();
  for (size_t i = 0; i < m_triples.size(); ++i) m_bySubject[m_triples[i].s].push_back(static_cast<int>(i));

  m_lists.clear();
  m_listWarnings.clear();
  const std::string rdf(vocab::kRdf);
  const TermId first = findIri(rdf + "first"), rest = findIri(rdf + "rest"), nil = findIri(rdf + "nil");
  if (nil != kNoTerm) m_lists[nil] = {};
  if (first == kNoTerm) return;
  std::unordered_map<TermId, std::pair<TermId, TermId>> cells;  // node -> (first, rest)
  std::unordered_map<TermId, int> cellLine;
  std::unordered_set<TermId> bad;
  for (const RdfTriple& t : m_triples) {
    if (t.p != first && t.p != rest) continue;
    auto [it, fresh] = cells.try_emplace(t.s, kNoTerm, kNoTerm);
    TermId& slot = t.p == first ? it->second.first : it->second.second;
    if (slot != kNoTerm && slot != t.o) bad.insert(t.s);
    slot = t.o;
    if (fresh) cellLine[t.s] = t.line;
  }
  for (const auto& [head, cell] : cells) {
    std::vector<TermId> items;
    std::unordered_set<TermId> seen;
    TermId node = head;
    std::string problem;
    while (node != nil) {
      auto c = cells.find(node);
      if (c == cells.end()) { problem = "a list cell without rdf:first/rdf:rest"; break; }
      if (bad.count(node)) { problem = "a list cell with two rdf:first or rdf:rest values"; break; }
      if (!seen.insert(node).second) { problem = "a list that loops back on itself"; break; }
      if (c->second.first == kNoTerm) { problem = "a list cell without rdf:first"; break; }
      if (c->second.second == kNoTerm) { problem = "a list cell without rdf:rest"; break; }
      items.push_back(c->second.first);
      node = c->second.second;
    }
    if (problem.empty()) {
      m_lists.emplace(head, std::move(items));
    } else {
      const RdfTriple* where = nullptr;
      for (int i : triplesAbout(head)) { where = &m_triples[static_cast<size_t>(i)]; break; }
      m_listWarnings.push_back({where ? m_files[static_cast<size_t>(where->file)] : std::string(), cellLine[head],
                            "malformed RDF list: " + problem + "; the construct that uses it is ignored"});
    }
  }
}

}  // namespace ogsgg
