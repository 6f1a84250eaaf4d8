#include "core/ontology/import_resolver.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>

#include <libxml/parser.h>
#include <libxml/tree.h>

#include "core/ontology/rdf_graph.h"
#include "core/util/text.h"

namespace ogsgg {
namespace {

namespace fs = std::filesystem;

const char* const kRdfExtensions[] = {".owl", ".ttl", ".rdf", ".nt", ".xml"};

bool isRdfFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return std::find(std::begin(kRdfExtensions), std::end(kRdfExtensions), ext) != std::end(kRdfExtensions);
}

std::vector<std::string> splitPath(const char* value) {
  std::vector<std::string> out;
  if (!value) return out;
  std::string part;
  for (const char* c = value;; ++c) {
    if (*c == ':' || *c == '\0') {
      if (!part.empty()) out.push_back(part);
      part.clear();
      if (*c == '\0') break;
    } else {
      part.push_back(*c);
    }
  }
  return out;
}

// The IRI without a trailing '#' or '/', and its last path segment.
std::string lastSegment(const std::string& iri) {
  std::string s = iri;
  while (!s.empty() && (s.back() == '#' || s.back() == '/')) s.pop_back();
  const size_t slash = s.rfind('/');
  return slash == std::string::npos ? s : s.substr(slash + 1);
}

std::string stripFragmentEnd(std::string iri) {
  while (!iri.empty() && (iri.back() == '#' || iri.back() == '/')) iri.pop_back();
  return iri;
}

std::string xmlAttr(xmlNode* node, const char* name) {
  xmlChar* v = xmlGetProp(node, reinterpret_cast<const xmlChar*>(name));
  if (!v) return {};
  std::string out(reinterpret_cast<const char*>(v));
  xmlFree(v);
  return out;
}

// <uri name="IRI" uri="file"/> anywhere in the catalog; xml:base on <catalog>/<group> prefixes relative files.
void readCatalogNode(xmlNode* node, const fs::path& base, std::map<std::string, std::string>& out) {
  for (xmlNode* n = node; n; n = n->next) {
    if (n->type != XML_ELEMENT_NODE) continue;
    fs::path here = base;
    const std::string localName = reinterpret_cast<const char*>(n->name);
    if (localName == "uri") {
      const std::string name = xmlAttr(n, "name");
      std::string target = xmlAttr(n, "uri");
      if (!name.empty() && !target.empty()) {
        if (target.starts_with("file://")) target = target.substr(7);
        fs::path file = fs::path(target).is_absolute() ? fs::path(target) : base / target;
        out.emplace(name, file.lexically_normal().string());
      }
    }
    if (n->children) {
      std::string groupBase = xmlAttr(n, "base");
      if (!groupBase.empty() && groupBase.starts_with("file://")) groupBase = groupBase.substr(7);
      if (!groupBase.empty()) here = fs::path(groupBase).is_absolute() ? fs::path(groupBase) : base / groupBase;
      readCatalogNode(n->children, here, out);
    }
  }
}

}  // namespace

ImportResolver::ImportResolver(ImportSearchOptions options) : m_options(std::move(options)) {
  if (m_options.useEnvironment)
    for (const std::string& p : splitPath(std::getenv("OGSGG_IMPORT_PATH"))) m_options.importPaths.push_back(p);
}

const std::vector<std::string>& ImportResolver::ontologyIrisOf(const std::string& path) {
  auto it = m_ontologyIris.find(path);
  if (it != m_ontologyIris.end()) return it->second;
  // Only the file's head: a big sibling file must not be parsed whole just to learn its IRI.
  return m_ontologyIris.emplace(path, RdfGraph::sniffOntologyIris(path)).first->second;
}

std::string notAnOntologyFile(const std::string& path) {
  if (std::string why = fileProblem(path); !why.empty()) return why;
  if (isRdfFile(fs::path(path))) return {};
  if (RdfGraph::looksLikeRdf(readHead(path, 4096))) return {};
  return "is not an ontology file (no .owl, .rdf, .ttl, .nt or .xml name, and it does not begin like RDF/XML or Turtle)";
}

std::optional<std::string> ImportResolver::fromCatalog(const std::string& iri, const std::string& dir, std::string& note) {
  const std::string catalog = (fs::path(dir) / "catalog-v001.xml").string();
  if (!fs::exists(catalog)) {
    note = catalog + " (absent)";
    return std::nullopt;
  }
  auto it = m_catalogs.find(catalog);
  if (it == m_catalogs.end()) {
    std::map<std::string, std::string> entries;
    // No network, no external entities: the catalog is read as plain XML.
    if (xmlDoc* doc = xmlReadFile(catalog.c_str(), nullptr, XML_PARSE_NONET | XML_PARSE_NOERROR | XML_PARSE_NOWARNING)) {
      readCatalogNode(xmlDocGetRootElement(doc), fs::path(dir), entries);
      xmlFreeDoc(doc);
    } else {
      note = catalog + " (not readable XML)";
    }
    it = m_catalogs.emplace(catalog, std::move(entries)).first;
  }
  auto entry = it->second.find(iri);
  if (entry == it->second.end()) entry = it->second.find(stripFragmentEnd(iri));
  if (entry == it->second.end()) {
    if (note.empty()) note = catalog + " (no entry)";
    return std::nullopt;
  }
  if (!fs::exists(entry->second)) {
    note = catalog + " (maps it to " + entry->second + ", which does not exist)";
    return std::nullopt;
  }
  return entry->second;
}

std::optional<std::string> ImportResolver::inFolder(const std::string& iri, const std::string& dir, std::string& how) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) return std::nullopt;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (e.is_regular_file() && isRdfFile(e.path()) && e.path().filename() != "catalog-v001.xml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  const std::string wanted = stripFragmentEnd(iri);
  // By name first: it needs no parsing. "…/SOMA.owl" matches SOMA.owl; "…/base" matches base.ttl.
  const std::string segment = lastSegment(iri);
  for (const fs::path& f : files) {
    if (f.filename().string() == segment || f.stem().string() == segment) {
      how = "same-name file in " + dir;
      return f.string();
    }
  }
  for (const fs::path& f : files) {
    for (const std::string& declared : ontologyIrisOf(f.string())) {
      if (stripFragmentEnd(declared) == wanted) {
        how = "ontology IRI of a file in " + dir;
        return f.string();
      }
    }
  }
  return std::nullopt;
}

std::optional<std::string> ImportResolver::fromRosPackage(const std::string& iri, std::string& note) {
  const std::string rest = iri.substr(std::string("package://").size());
  const size_t slash = rest.find('/');
  const std::string package = rest.substr(0, slash);
  const std::string inside = slash == std::string::npos ? "" : rest.substr(slash + 1);
  const std::vector<std::string> roots = m_options.useEnvironment ? splitPath(std::getenv("ROS_PACKAGE_PATH")) : std::vector<std::string>{};
  if (roots.empty()) {
    note = "ROS_PACKAGE_PATH (not set)";
    return std::nullopt;
  }
  for (const std::string& root : roots) {
    std::error_code ec;
    std::vector<fs::path> candidates{fs::path(root) / package};
    if (fs::path(root).filename() == package) candidates.push_back(root);
    for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, ec);
         it != fs::recursive_directory_iterator(); it.increment(ec)) {
      if (ec) break;
      if (it.depth() > 3) it.disable_recursion_pending();
      if (it->is_directory(ec) && it->path().filename() == package && fs::exists(it->path() / "package.xml")) candidates.push_back(it->path());
    }
    for (const fs::path& pkg : candidates) {
      const fs::path file = pkg / inside;
      if (fs::exists(file, ec) && fs::is_regular_file(file, ec)) return file.string();
    }
  }
  note = "ROS package " + package + " in ROS_PACKAGE_PATH=" + join(roots, ":") + " (no " + inside + ")";
  return std::nullopt;
}

ImportResolution ImportResolver::resolve(const std::string& iri, const std::string& fromDir) {
  ImportResolution r;
  if (iri.starts_with("file://")) {
    const std::string path = iri.substr(7);
    std::error_code ec;
    if (fs::exists(path, ec)) return {path, "file IRI", {}};
    r.searched.push_back(path + " (file IRI; no such file)");
    return r;
  }
  if (iri.starts_with("package://")) {
    std::string note;
    if (auto p = fromRosPackage(iri, note)) return {*p, "ROS package", {}};
    r.searched.push_back(note);
    return r;
  }
  std::string note;
  if (auto p = fromCatalog(iri, fromDir, note)) return {*p, "catalog " + (fs::path(fromDir) / "catalog-v001.xml").string(), {}};
  r.searched.push_back("catalog " + note);
  std::string how;
  if (auto p = inFolder(iri, fromDir, how)) return {*p, how, {}};
  r.searched.push_back("folder " + fromDir + " (no file with that ontology IRI or name)");
  for (const std::string& dir : m_options.importPaths) {
    if (auto p = inFolder(iri, dir, how)) return {*p, "import path: " + how, {}};
    r.searched.push_back("import path " + dir + (fs::is_directory(dir) ? " (no match)" : " (not a folder)"));
  }
  if (m_options.importPaths.empty()) r.searched.push_back("no --import-path or OGSGG_IMPORT_PATH folders");
  return r;
}

}  // namespace ogsgg
