// Ontology::load: the main file and, transitively, its owl:imports, resolved offline
// (import_resolver.h), into one graph; cycles and duplicates are loaded once.

#include <algorithm>
#include <deque>
#include <filesystem>
#include <set>

#include "core/ontology/import_resolver.h"
#include "core/ontology/ontology.h"
#include "core/util/text.h"

namespace ogsgg {

const char* importStatusName(ImportRecord::Status status) {
  switch (status) {
    case ImportRecord::Status::Main: return "main file";
    case ImportRecord::Status::Loaded: return "loaded";
    case ImportRecord::Status::AlreadyLoaded: return "already loaded";
    case ImportRecord::Status::Unresolved: return "unresolved";
    case ImportRecord::Status::NotFollowed: return "not followed";
  }
  return "?";
}

class OntologyLoader {
 public:
  static Result<Ontology> load(const std::string& path, const OntologyLoadOptions& options);
};

namespace {

namespace fs = std::filesystem;

std::string canonical(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(path, ec);
  return ec ? fs::absolute(path).lexically_normal().string() : p.string();
}

std::string stripEnd(std::string iri) {
  while (!iri.empty() && (iri.back() == '#' || iri.back() == '/')) iri.pop_back();
  return iri;
}

// Ontology IRIs, version IRIs and owl:imports of one file of the graph, with the imports' lines.
struct FileHeader {
  std::vector<std::string> iris;
  std::vector<std::pair<std::string, int>> imports;
};

FileHeader headerOf(const RdfGraph& g, int file) {
  const std::string owl(vocab::kOwl), rdf(vocab::kRdf);
  const TermId type = g.findIri(rdf + "type"), ontology = g.findIri(owl + "Ontology"), version = g.findIri(owl + "versionIRI"),
               imports = g.findIri(owl + "imports");
  FileHeader h;
  for (const RdfTriple& t : g.triples()) {
    if (t.file != file) continue;
    if (type != kNoTerm && t.p == type && t.o == ontology && g.isIri(t.s)) h.iris.push_back(g.term(t.s).value);
    if (version != kNoTerm && t.p == version && g.isIri(t.o)) h.iris.push_back(g.term(t.o).value);
    if (imports != kNoTerm && t.p == imports && g.isIri(t.o)) h.imports.emplace_back(g.term(t.o).value, t.line);
  }
  return h;
}

}  // namespace

Result<Ontology> OntologyLoader::load(const std::string& path, const OntologyLoadOptions& options) {
  RdfGraph graph;
  if (auto s = graph.addFile(path, options.rdf); !s) return s.error();
  std::vector<ImportRecord> records;
  std::vector<OntologyNote> notes;
  const FileHeader mainHeader = headerOf(graph, 0);
  records.push_back({mainHeader.iris.empty() ? "" : mainHeader.iris.front(), -1, ImportRecord::Status::Main, path, "main file", {}, 0});

  std::set<std::string> loadedPaths{canonical(path)};
  std::set<std::string> loadedIris;
  for (const std::string& iri : mainHeader.iris) loadedIris.insert(stripEnd(iri));

  ImportResolver resolver({options.importPaths, options.useEnvironment});
  std::deque<int> queue{0};  // records whose file's imports are still to follow
  while (!queue.empty()) {
    const int parent = queue.front();
    queue.pop_front();
    const ImportRecord from = records[static_cast<size_t>(parent)];
    const FileHeader header = parent == 0 ? mainHeader : headerOf(graph, from.file);
    for (const auto& [iri, line] : header.imports) {
      ImportRecord rec{iri, parent, ImportRecord::Status::Loaded, "", "", {}, -1};
      if (options.imports == ImportMode::None) {
        rec.status = ImportRecord::Status::NotFollowed;
        records.push_back(rec);
        continue;
      }
      if (loadedIris.count(stripEnd(iri))) {
        rec.status = ImportRecord::Status::AlreadyLoaded;
        records.push_back(rec);
        continue;
      }
      const std::string fromDir = fs::path(canonical(from.path)).parent_path().string();
      ImportResolution found = resolver.resolve(iri, fromDir);
      if (found.path.empty()) {
        rec.status = ImportRecord::Status::Unresolved;
        rec.searched = found.searched;
        const std::string message = "owl:imports <" + iri + "> could not be resolved offline; looked in: " + join(found.searched, "; ");
        if (options.strictImports) return makeFileError(from.path, message + " (--strict-imports)", line);
        notes.push_back({OntologyNote::Kind::Warning, "", message, from.path, line});
        records.push_back(rec);
        continue;
      }
      rec.path = found.path;
      rec.how = found.how;
      const std::string key = canonical(found.path);
      if (loadedPaths.count(key)) {
        rec.status = ImportRecord::Status::AlreadyLoaded;
        records.push_back(rec);
        continue;
      }
      if (const std::string why = notAnOntologyFile(found.path); !why.empty())
        return makeFileError(from.path, "owl:imports <" + printable(iri, 200) + "> leads to " + found.path + ", which " + why, line);
      if (auto s = graph.addFile(found.path); !s) {
        Error e = s.error();
        e.message += " (imported as <" + iri + "> by " + from.path + ")";
        return e;
      }
      rec.file = static_cast<int>(graph.files().size()) - 1;
      loadedPaths.insert(key);
      loadedIris.insert(stripEnd(iri));
      for (const std::string& own : headerOf(graph, rec.file).iris) loadedIris.insert(stripEnd(own));
      records.push_back(rec);
      queue.push_back(static_cast<int>(records.size()) - 1);
    }
  }

  auto onto = Ontology::fromGraph(graph);
  if (!onto) return onto.error();
  Ontology out = std::move(onto).value();
  out.m_imports = std::move(records);
  out.m_report.insert(out.m_report.begin(), notes.begin(), notes.end());
  return out;
}

Result<Ontology> Ontology::load(const std::string& path, const OntologyLoadOptions& options) {
  return OntologyLoader::load(path, options);
}

}  // namespace ogsgg
