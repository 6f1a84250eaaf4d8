#include "core/detect/detector_labels.h"

#include <algorithm>
#include <map>

#include "core/util/text.h"

namespace ogsgg {

Result<std::vector<std::string>> parseClassNames(const std::string& text, const std::string& file) {
  std::vector<std::string> names;
  std::map<std::string, int> lineOf;
  size_t start = 0;
  int line = 0;
  std::vector<int> blank;
  while (start < text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    std::string name = text.substr(start, end - start);
    start = end + 1;
    ++line;
    while (!name.empty() && (name.back() == '\r' || name.back() == ' ' || name.back() == '\t')) name.pop_back();
    if (name.empty()) {
      blank.push_back(line);
      continue;
    }
    if (!blank.empty()) return makeFileError(file, "empty class name (class ids are line numbers, so a blank line would shift them)", blank.front());
    const bool control = std::any_of(name.begin(), name.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 && c != '\t'; });
    if (control || invalidUtf8At(name) != std::string::npos)
      return makeFileError(file, "class name \"" + printable(name, 80) + "\" is not plain UTF-8 text", line);
    if (auto [it, added] = lineOf.emplace(name, line); !added)
      return makeFileError(file, "repeats the class name \"" + printable(name, 80) + "\" of line " + std::to_string(it->second), line);
    names.push_back(std::move(name));
  }
  if (names.empty()) return makeFileError(file, "holds no class names");
  return names;
}

Result<std::vector<std::string>> readClassNames(const std::string& path) {
  std::string text;
  if (!readTextFile(path, text)) return makeFileError(path, readProblem(path));
  return parseClassNames(text, path);
}

DetectorLabels DetectorLabels::identity(const std::vector<std::string>& detectorNames) {
  DetectorLabels l;
  l.detectorNames = detectorNames;
  for (const std::string& n : detectorNames) l.classOf.push_back(l.classes.add(n));
  return l;
}

Result<DetectorLabels> DetectorLabels::fromMap(const NameMapTable& map, const std::vector<std::string>& detectorNames) {
  DetectorLabels l;
  l.detectorNames = detectorNames;
  l.classOf.assign(detectorNames.size(), -1);
  std::map<std::string, int> index;
  for (size_t i = 0; i < detectorNames.size(); ++i) index.emplace(detectorNames[i], static_cast<int>(i));
  std::vector<int> lineOf(detectorNames.size(), 0);
  std::string unknown;
  for (const MapEntry& e : map.entries) {
    const int target = l.classes.add(e.target);
    for (const std::string& source : e.sources) {
      auto it = index.find(source);
      if (it == index.end()) {
        unknown += (unknown.empty() ? "" : ", ") + ("\"" + printable(source, 60) + "\" (line " + std::to_string(e.line) + ")");
        continue;
      }
      const size_t d = static_cast<size_t>(it->second);
      if (l.classOf[d] >= 0 && l.classOf[d] != target)
        return makeFileError(map.file, "[" + map.table + "] maps the detector class \"" + printable(source, 60) + "\" to both \"" +
                                           l.classes.name(l.classOf[d]) + "\" (line " + std::to_string(lineOf[d]) + ") and \"" + e.target + "\"",
                             e.line);
      l.classOf[d] = target;
      lineOf[d] = e.line;
    }
  }
  if (!unknown.empty()) return makeFileError(map.file, "[" + map.table + "] names detector classes the names file does not have: " + unknown);
  return l;
}

Result<DetectorLabels> DetectorLabels::load(const std::vector<std::string>& detectorNames, const std::string& classMapFile, const std::string& mapName) {
  if (classMapFile.empty()) return identity(detectorNames);
  auto map = readNameMap(classMapFile, mapName, "class_map");
  if (!map) return map.error();
  return fromMap(*map, detectorNames);
}

int DetectorLabels::mappedCount() const {
  int n = 0;
  for (int c : classOf) n += c >= 0 ? 1 : 0;
  return n;
}

}  // namespace ogsgg
