#include "core/util/text.h"

#include <cctype>
#include <fstream>
#include <sstream>

namespace ogsgg {

std::string matchKey(std::string_view name) {
  std::string key;
  key.reserve(name.size());
  for (unsigned char c : name) {
    if (std::isspace(c) || c == '_') continue;
    key.push_back(static_cast<char>(std::tolower(c)));
  }
  return key;
}

std::string splitWords(std::string_view name) {
  std::string out;
  for (size_t i = 0; i < name.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(name[i]);
    if (c == '_' || std::isspace(c)) {
      if (!out.empty() && out.back() != ' ') out.push_back(' ');
      continue;
    }
    const bool upper = std::isupper(c);
    if (upper && i > 0 && !out.empty() && out.back() != ' ') {
      const unsigned char prev = static_cast<unsigned char>(name[i - 1]);
      const bool nextLower = i + 1 < name.size() && std::islower(static_cast<unsigned char>(name[i + 1]));
      // "WalkingFrame" -> "walking frame"; "TVStand" -> "tv stand"; "COCO" stays one word.
      if (std::islower(prev) || std::isdigit(prev) || (std::isupper(prev) && nextLower)) out.push_back(' ');
    }
    out.push_back(static_cast<char>(std::tolower(c)));
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

std::string iriFragment(std::string_view iri) {
  size_t pos = iri.rfind('#');
  if (pos == std::string_view::npos || pos + 1 == iri.size()) {
    std::string_view trimmed = iri;
    while (!trimmed.empty() && trimmed.back() == '/') trimmed.remove_suffix(1);
    pos = trimmed.rfind('/');
    if (pos == std::string_view::npos) return std::string(trimmed);
    return std::string(trimmed.substr(pos + 1));
  }
  return std::string(iri.substr(pos + 1));
}

std::string trim(std::string_view s) {
  size_t b = 0, e = s.size();
  while (b < e && std::isspace(static_cast<unsigned char>(s[b]))) ++b;
  while (e > b && std::isspace(static_cast<unsigned char>(s[e - 1]))) --e;
  return std::string(s.substr(b, e - b));
}

std::vector<std::string> nameLines(std::string_view text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string line = trim(text.substr(start, end - start));
    if (!line.empty() && line[0] != '#') out.push_back(line);
    start = end + 1;
  }
  return out;
}

std::string join(const std::vector<std::string>& parts, std::string_view separator) {
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) {
    if (i) out += separator;
    out += parts[i];
  }
  return out;
}

bool readFile(const std::string& path, std::string& out) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  std::ostringstream ss;
  ss << in.rdbuf();
  out = ss.str();
  return true;
}

}  // namespace ogsgg
