#include "core/util/text.h"

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace ogsgg {

bool naturalLess(std::string_view a, std::string_view b) {
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  size_t i = 0, j = 0;
  int zeros = 0;  // the first difference in leading zeros: a tie-breaker only
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      const size_t si = i, sj = j;
      while (i < a.size() && a[i] == '0') ++i;
      while (j < b.size() && b[j] == '0') ++j;
      const size_t ni = i, nj = j;
      while (i < a.size() && digit(a[i])) ++i;
      while (j < b.size() && digit(b[j])) ++j;
      if (i - ni != j - nj) return i - ni < j - nj;  // fewer significant digits: smaller
      if (const int c = a.substr(ni, i - ni).compare(b.substr(nj, j - nj)); c != 0) return c < 0;
      if (!zeros && ni - si != nj - sj) zeros = ni - si < nj - sj ? -1 : 1;
      continue;
    }
    if (a[i] != b[j]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
    ++i;
    ++j;
  }
  if (a.size() - i != b.size() - j) return a.size() - i < b.size() - j;
  return zeros < 0;
}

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
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;  // follows symlinks: a link to /dev/zero is refused
  std::ifstream in(path, std::ios::binary);
  if (!in) return false;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return false;
  out.resize(static_cast<size_t>(size));
  in.read(out.data(), static_cast<std::streamsize>(size));
  out.resize(static_cast<size_t>(in.gcount()));  // the file may have shrunk meanwhile
  return !in.bad();
}

std::string fileProblem(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) return "no such file";
  if (fs::is_directory(st)) return "is a folder, not a file";
  if (!fs::is_regular_file(st)) return "is a device, FIFO or socket, not a regular file";
  std::ifstream in(path, std::ios::binary);
  if (!in) return "cannot be opened (permission denied?)";
  return {};
}

std::string readHead(const std::string& path, size_t n) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return {};
  std::ifstream in(path, std::ios::binary);
  std::string head(n, '\0');
  in.read(head.data(), static_cast<std::streamsize>(n));
  head.resize(static_cast<size_t>(std::max<std::streamsize>(0, in.gcount())));
  return head;
}

namespace {
constexpr size_t kTextProbe = 64 * 1024;
}  // namespace

bool readTextFile(const std::string& path, std::string& out) {
  if (readHead(path, kTextProbe).find('\0') != std::string::npos) return false;
  return readFile(path, out);
}

std::string readProblem(const std::string& path) {
  std::string why = fileProblem(path);
  if (!why.empty()) return why;
  if (readHead(path, kTextProbe).find('\0') != std::string::npos)
    return "is not a text file (a NUL byte in its first 64 KiB: binary, or a sparse file of zeros)";
  return "cannot be read";
}

namespace {

// Length of the well-formed UTF-8 sequence at text[i] (1 for ASCII), or 0.
size_t utf8Length(std::string_view text, size_t i) {
  const auto c = static_cast<unsigned char>(text[i]);
  size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 && c >= 0xC2 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E && c <= 0xF4 ? 4 : 0;
  if (len > 1) {
    if (i + len > text.size()) return 0;
    for (size_t k = 1; k < len; ++k)
      if ((static_cast<unsigned char>(text[i + k]) >> 6) != 0x2) return 0;
  }
  return len;
}

}  // namespace

size_t invalidUtf8At(std::string_view text) {
  for (size_t i = 0; i < text.size();) {
    const size_t len = utf8Length(text, i);
    if (!len) return i;
    i += len;
  }
  return std::string_view::npos;
}

int lineOfOffset(std::string_view text, size_t offset) {
  offset = std::min(offset, text.size());
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(offset), '\n'));
}

std::string printable(std::string_view text, size_t limit) {
  std::string out;
  size_t i = 0;
  while (i < text.size() && out.size() < limit) {
    const auto c = static_cast<unsigned char>(text[i]);
    size_t len = utf8Length(text, i);
    if (len == 1 && c >= 0x20 && c != 0x7F) {
      out.push_back(static_cast<char>(c));
    } else if (len > 1) {
      out.append(text.substr(i, len));
    } else {
      static const char* hex = "0123456789abcdef";
      if (c == '\n') out += "\\n";
      else if (c == '\t') out += "\\t";
      else if (c == '\r') out += "\\r";
      else out += std::string("\\x") + hex[c >> 4] + hex[c & 15];
      len = 1;
    }
    i += len;
  }
  if (i < text.size()) out += "…";
  return out;
}

}  // namespace ogsgg
