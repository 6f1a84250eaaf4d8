#include "core/model/semantic_vectors.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <set>
#include <sstream>

#include "core/util/atomic_file.h"
#include "core/util/text.h"

namespace ogsgg {
namespace {

bool parseFloat(std::string_view s, float& v) {
  auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size();
}

std::vector<std::string_view> fields(std::string_view line) {
  std::vector<std::string_view> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    size_t j = i;
    while (j < line.size() && line[j] != ' ' && line[j] != '\t') ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

}  // namespace

const float* SemanticVectors::find(const std::string& token) const {
  auto it = m_index.find(token);
  return it == m_index.end() ? nullptr : &m_data[it->second * static_cast<size_t>(m_dim)];
}

void SemanticVectors::add(const std::string& token, const std::vector<float>& vector) {
  if (m_dim == 0) m_dim = static_cast<int>(vector.size());
  auto [it, fresh] = m_index.emplace(token, m_words.size());
  if (fresh) {
    m_words.push_back(token);
    m_data.insert(m_data.end(), vector.begin(), vector.end());
  } else {
    std::copy(vector.begin(), vector.end(), m_data.begin() + static_cast<std::ptrdiff_t>(it->second * static_cast<size_t>(m_dim)));
  }
}

namespace {
// The widest embedding read (fastText and GloVe use 50-1,000): bounds what a header may claim.
constexpr long long kMaxVectorDim = 100000;
}  // namespace

Result<SemanticVectors> SemanticVectors::load(const std::string& path) {
  std::string bytes;
  // The first line is text in every format (word2vec binary starts "count dim\n"): a NUL in it means
  // this is no vector file, found before the whole file is read.
  {
    const std::string head = readHead(path, 4096);
    const size_t eol = head.find('\n');
    if (head.substr(0, eol).find('\0') != std::string::npos)
      return makeFileError(path, "is not a word-vector file (a NUL byte in its first line)");
  }
  if (!readFile(path, bytes)) return makeFileError(path, readProblem(path));
  if (bytes.empty()) return makeFileError(path, "is empty: expected word vectors (.vec text or word2vec binary)");
  SemanticVectors v;
  const size_t firstEnd = bytes.find('\n');
  const std::string_view first(bytes.data(), firstEnd == std::string::npos ? bytes.size() : firstEnd);
  const auto head = fields(first);
  long long count = 0, dim = 0;
  const bool header = head.size() == 2 && std::from_chars(head[0].data(), head[0].data() + head[0].size(), count).ec == std::errc() &&
                      std::from_chars(head[1].data(), head[1].data() + head[1].size(), dim).ec == std::errc() && dim > 0;
  if (header && (dim > kMaxVectorDim || count < 0 || count > static_cast<long long>(bytes.size())))
    return makeFileError(path, "its header \"" + printable(first, 60) + "\" claims " + std::to_string(count) + " vectors of " + std::to_string(dim) +
                                   " dimensions, which the file cannot hold (at most " + std::to_string(kMaxVectorDim) + " dimensions are read)", 1);
  // word2vec binary: "N D\n" then N times "word " + D little-endian float32 (+ optional '\n').
  if (header && firstEnd != std::string::npos) {
    const std::string_view rest(bytes.data() + firstEnd + 1, bytes.size() - firstEnd - 1);
    const bool binary = std::any_of(rest.begin(), rest.begin() + static_cast<std::ptrdiff_t>(std::min<size_t>(rest.size(), 4096)),
                                    [](char c) { return c == '\0' || (static_cast<unsigned char>(c) < 32 && c != '\n' && c != '\t' && c != '\r'); });
    if (binary) {
      v.m_dim = static_cast<int>(dim);
      size_t at = firstEnd + 1;
      for (long long i = 0; i < count; ++i) {
        while (at < bytes.size() && (bytes[at] == '\n' || bytes[at] == ' ')) ++at;
        const size_t space = bytes.find(' ', at);
        if (space == std::string::npos || space + 1 + static_cast<size_t>(dim) * 4 > bytes.size())
          return makeFileError(path, "word2vec binary is truncated at vector " + std::to_string(i + 1) + " of " + std::to_string(count));
        const std::string_view word(bytes.data() + at, space - at);
        // A word is text: float bytes here mean the header's dimension is wrong.
        if (word.empty() || invalidUtf8At(word) != std::string_view::npos ||
            std::any_of(word.begin(), word.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20; }))
          return makeFileError(path, "word2vec binary: vector " + std::to_string(i + 1) + " does not start with a word; is the header's dimension (" +
                                         std::to_string(dim) + ") right?");
        std::vector<float> vec(static_cast<size_t>(dim));
        std::memcpy(vec.data(), bytes.data() + space + 1, static_cast<size_t>(dim) * 4);
        v.add(std::string(word), vec);
        at = space + 1 + static_cast<size_t>(dim) * 4;
      }
      while (at < bytes.size() && std::isspace(static_cast<unsigned char>(bytes[at]))) ++at;
      if (at != bytes.size())
        return makeFileError(path, "word2vec binary: data continues after the " + std::to_string(count) +
                                       " vectors its header announces (is its dimension, " + std::to_string(dim) + ", right?)");
      return v;
    }
  }
  // Text: "word v1 ... vD" per line; the first line may be the "count dim" header.
  size_t lineStart = header ? firstEnd + 1 : 0;
  int lineNo = header ? 1 : 0;
  std::vector<float> vec;
  while (lineStart < bytes.size()) {
    size_t end = bytes.find('\n', lineStart);
    if (end == std::string::npos) end = bytes.size();
    std::string_view line(bytes.data() + lineStart, end - lineStart);
    lineStart = end + 1;
    ++lineNo;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    const auto f = fields(line);
    if (f.empty()) continue;
    if (v.m_dim == 0) v.m_dim = header ? static_cast<int>(dim) : static_cast<int>(f.size()) - 1;
    if (v.m_dim <= 0 || static_cast<int>(f.size()) != v.m_dim + 1)
      return makeFileError(path, "expected a word and " + std::to_string(v.m_dim) + " numbers, found " + std::to_string(f.size()) + " fields", lineNo);
    vec.resize(static_cast<size_t>(v.m_dim));
    for (int k = 0; k < v.m_dim; ++k)
      if (!parseFloat(f[static_cast<size_t>(k) + 1], vec[static_cast<size_t>(k)]))
        return makeFileError(path, "\"" + printable(f[static_cast<size_t>(k) + 1], 40) + "\" is not a number", lineNo);
    v.add(std::string(f[0]), vec);
  }
  if (v.size() == 0) return makeFileError(path, "holds no vectors");
  if (header && static_cast<long long>(v.size()) != count)
    return makeFileError(path, "its header announces " + std::to_string(count) + " vectors, the file holds " + std::to_string(v.size()));
  return v;
}

std::vector<std::string> SemanticVectors::words(const std::string& name) {
  std::vector<std::string> out;
  std::istringstream in(splitWords(name));
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

SemanticVectors::Lookup SemanticVectors::lookup(const std::string& name, bool normalize) const {
  Lookup r;
  r.vector.assign(static_cast<size_t>(m_dim), 0.f);
  const std::vector<std::string> w = words(name);
  const float* whole = nullptr;
  if (w.size() > 1) {
    whole = find(join(w, "_"));
    if (!whole) whole = find(join(w, ""));
  } else if (w.size() == 1) {
    whole = find(w[0]);
  }
  if (whole) {
    std::copy(whole, whole + m_dim, r.vector.begin());
  } else {
    int used = 0;
    for (const std::string& word : w) {
      const float* v = find(word);
      if (!v) {
        r.missing.push_back(word);
        continue;
      }
      for (int k = 0; k < m_dim; ++k) r.vector[static_cast<size_t>(k)] += v[k];
      ++used;
    }
    if (used > 1)
      for (float& x : r.vector) x /= static_cast<float>(used);
    if (w.empty()) r.missing.push_back(name);
  }
  if (normalize) {
    double norm = 0;
    for (float x : r.vector) norm += static_cast<double>(x) * x;
    if (norm > 0)
      for (float& x : r.vector) x = static_cast<float>(x / std::sqrt(norm));
  }
  return r;
}

std::vector<std::string> SemanticVectors::missing(const std::vector<std::string>& names) const {
  std::vector<std::string> out;
  for (const std::string& n : names)
    if (!lookup(n).found()) out.push_back(n);
  return out;
}

Status SemanticVectors::writeSubset(const std::vector<std::string>& names, const std::string& path) const {
  SemanticVectors subset(m_dim);
  for (const std::string& n : names) {
    const std::vector<std::string> w = words(n);
    std::vector<std::string> tokens{join(w, "_"), join(w, "")};
    tokens.insert(tokens.end(), w.begin(), w.end());
    for (const std::string& t : tokens)
      if (const float* v = find(t)) subset.add(t, std::vector<float>(v, v + m_dim));
  }
  return subset.write(path);
}

Status SemanticVectors::write(const std::string& path, bool binary) const {
  std::string out = std::to_string(m_words.size()) + " " + std::to_string(m_dim) + "\n";
  char buf[32];
  for (size_t i = 0; i < m_words.size(); ++i) {
    const float* v = &m_data[i * static_cast<size_t>(m_dim)];
    out += m_words[i];
    if (binary) {
      out += ' ';
      out.append(reinterpret_cast<const char*>(v), static_cast<size_t>(m_dim) * 4);
      out += '\n';
      continue;
    }
    for (int k = 0; k < m_dim; ++k) {
      auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v[k]);
      out += ' ';
      out.append(buf, end);
    }
    out += '\n';
  }
  return writeFileAtomic(path, out);
}

}  // namespace ogsgg
