#include "core/pipeline/predicate_map.h"

#include <algorithm>
#include <map>
#include <sstream>

#include <toml++/toml.h>

#include "core/util/text.h"

namespace ogsgg {
namespace {

std::map<std::string, int> keyIndex(const Vocabulary& v) {
  std::map<std::string, int> out;
  for (int i = 0; i < v.size(); ++i) out.emplace(matchKey(v.name(i)), i);
  return out;
}

}  // namespace

Result<NameMapTable> parseNameMap(const std::string& text, const std::string& file, const std::string& mapName, const std::string& kind) {
  toml::table root;
  try {
    root = toml::parse(text, file);
  } catch (const toml::parse_error& e) {
    return makeFileError(file, std::string("is not valid TOML: ") + std::string(e.description()), static_cast<int>(e.source().begin.line));
  }
  NameMapTable out;
  out.file = file;
  out.table = mapName + "." + kind;
  const toml::table* section = root[mapName][kind].as_table();
  if (!section) {
    std::vector<std::string> present;
    for (auto&& [name, node] : root)
      if (const toml::table* t = node.as_table())
        if (t->contains(kind)) present.push_back("[" + std::string(name.str()) + "." + kind + "]");
    return makeFileError(file, "has no [" + out.table + "] table" + (present.empty() ? "" : " (it has " + join(present, ", ") + ")"));
  }
  for (auto&& [key, node] : *section) {
    MapEntry e;
    e.target = std::string(key.str());
    e.line = static_cast<int>(node.source().begin.line);
    const toml::array* list = node.as_array();
    if (!list) return makeFileError(file, "[" + out.table + "] \"" + e.target + "\" must be a list of names", e.line);
    for (const toml::node& item : *list) {
      auto s = item.value<std::string>();
      if (!s) return makeFileError(file, "[" + out.table + "] \"" + e.target + "\" must list strings", e.line);
      e.sources.push_back(*s);
    }
    out.entries.push_back(std::move(e));
  }
  std::sort(out.entries.begin(), out.entries.end(), [](const MapEntry& a, const MapEntry& b) { return a.line < b.line; });
  return out;
}

Result<NameMapTable> readNameMap(const std::string& path, const std::string& mapName, const std::string& kind) {
  std::string text;
  if (!readTextFile(path, text)) return makeFileError(path, readProblem(path));
  return parseNameMap(text, path, mapName, kind);
}

Result<PredicateMap> PredicateMap::bind(const NameMapTable& table, const Ontology& ontology, const Vocabulary& sourcePredicates) {
  PredicateMap m;
  m.targetsOf.assign(static_cast<size_t>(sourcePredicates.size()), {});
  const auto sources = keyIndex(sourcePredicates);
  std::vector<std::string> unknownTargets, unknownSources;
  std::map<int, std::vector<std::string>> listedUnder;  // source id -> targets it appears under
  for (const MapEntry& e : table.entries) {
    const NameMatch match = ontology.matchProperty(e.target);
    int target = -1;
    if (!match.ok()) {
      unknownTargets.push_back("\"" + e.target + "\"" + (match.candidates.empty() ? "" : " (ambiguous)"));
    } else {
      target = m.targets.add(ontology.property(match.index).label);
      if (target == static_cast<int>(m.targetProperty.size())) m.targetProperty.push_back(match.index);
    }
    for (const std::string& s : e.sources) {
      auto it = sources.find(matchKey(s));
      if (it == sources.end()) {
        unknownSources.push_back("\"" + s + "\"");
        continue;
      }
      if (target < 0) continue;
      auto& list = m.targetsOf[static_cast<size_t>(it->second)];
      if (std::find(list.begin(), list.end(), target) == list.end()) list.push_back(target);
      listedUnder[it->second].push_back(m.targets.name(target));
    }
  }
  if (!unknownTargets.empty() || !unknownSources.empty()) {
    std::string message = "[" + table.table + "]:";
    if (!unknownTargets.empty()) message += " not ontology predicates: " + join(unknownTargets, ", ") + ";";
    if (!unknownSources.empty()) message += " not in the source dataset's predicates: " + join(unknownSources, ", ") + ";";
    message.pop_back();
    return makeFileError(table.file, message);
  }
  for (const auto& [source, targets] : listedUnder)
    if (targets.size() > 1)
      m.warnings.push_back("source predicate \"" + sourcePredicates.name(source) + "\" is listed under " + join(targets, " and ") +
                           ": where the classes decide (domain/range), the triplet goes to those that admit it; otherwise --ambiguous decides");
  return m;
}

ClassBinding ClassBinding::byLabel(const Ontology& ontology, const Vocabulary& sourceClasses) {
  ClassBinding b;
  for (const std::string& name : sourceClasses.names()) {
    const NameMatch m = ontology.matchClass(name);
    b.ontologyClass.push_back(m.index);
    if (!m.ok() && !m.candidates.empty()) b.warnings.push_back("class \"" + name + "\" matches several ontology classes; left unmatched");
  }
  return b;
}

Result<ClassBinding> ClassBinding::fromMap(const NameMapTable& table, const Ontology& ontology, const Vocabulary& sourceClasses) {
  ClassBinding b;
  b.ontologyClass.assign(static_cast<size_t>(sourceClasses.size()), -1);
  const auto sources = keyIndex(sourceClasses);
  std::vector<std::string> unknownTargets, unknownSources;
  for (const MapEntry& e : table.entries) {
    const NameMatch match = ontology.matchClass(e.target);
    if (!match.ok()) unknownTargets.push_back("\"" + e.target + "\"");
    for (const std::string& s : e.sources) {
      auto it = sources.find(matchKey(s));
      if (it == sources.end()) {
        unknownSources.push_back("\"" + s + "\"");
        continue;
      }
      if (!match.ok()) continue;
      int& slot = b.ontologyClass[static_cast<size_t>(it->second)];
      if (slot >= 0 && slot != match.index)
        b.warnings.push_back("source class \"" + s + "\" is mapped to both " + ontology.cls(slot).label + " and " + ontology.cls(match.index).label +
                             "; the first is used");
      else slot = match.index;
    }
  }
  if (!unknownTargets.empty() || !unknownSources.empty()) {
    std::string message = "[" + table.table + "]:";
    if (!unknownTargets.empty()) message += " not ontology classes: " + join(unknownTargets, ", ") + ";";
    if (!unknownSources.empty()) message += " not in the source dataset's classes: " + join(unknownSources, ", ") + ";";
    message.pop_back();
    return makeFileError(table.file, message);
  }
  return b;
}

size_t ClassBinding::boundCount() const {
  return static_cast<size_t>(std::count_if(ontologyClass.begin(), ontologyClass.end(), [](int c) { return c >= 0; }));
}

std::vector<std::vector<int>> PredicateMap::sourcesOf(const Vocabulary& predicates) const {
  std::vector<std::vector<int>> out(static_cast<size_t>(predicates.size()));
  for (int j = 0; j < predicates.size(); ++j)
    for (size_t s = 0; s < targetsOf.size(); ++s)
      for (int t : targetsOf[s])
        if (matchKey(targets.name(t)) == matchKey(predicates.name(j))) out[static_cast<size_t>(j)].push_back(static_cast<int>(s));
  return out;
}

}  // namespace ogsgg
