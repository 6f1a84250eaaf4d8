#include "core/model/wordnet_embedding.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <deque>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

#include "core/util/text.h"

namespace ogsgg {
namespace {

uint64_t fnv1a(const std::string& s) {
  uint64_t h = 1469598103934665603ull;
  for (unsigned char c : s) h = (h ^ c) * 1099511628211ull;
  return h;
}

// A seeded random unit direction per feature name.
std::vector<float> direction(const std::string& feature, int dim, unsigned long long seed) {
  std::mt19937_64 rng(fnv1a(feature) ^ (seed * 0x9E3779B97F4A7C15ull));
  std::normal_distribution<float> g(0, 1);
  std::vector<float> v(static_cast<size_t>(dim));
  double norm = 0;
  for (float& x : v) {
    x = g(rng);
    norm += static_cast<double>(x) * x;
  }
  for (float& x : v) x = static_cast<float>(x / std::sqrt(norm));
  return v;
}

const std::set<std::string>& stopWords() {
  static const std::set<std::string> words{"a", "an", "the", "of", "or", "and", "to", "in", "for", "on", "with", "by", "as", "at",
                                           "that", "which", "is", "are", "be", "used", "usually", "especially", "something", "from",
                                           "its", "it", "one", "some", "any", "e.g.", "etc", "such", "into", "who", "has", "have"};
  return words;
}

}  // namespace

Result<WordNetEmbedding> WordNetEmbedding::load(const std::string& dir) {
  WordNetEmbedding e;
  std::ifstream index(dir + "/index.noun");
  if (!index) return makeFileError(dir + "/index.noun", "cannot be read (install Debian's wordnet-base)");
  std::string line;
  while (std::getline(index, line)) {
    if (line.empty() || line[0] == ' ') continue;  // license header lines start with spaces
    std::istringstream in(line);
    std::string lemma, pos;
    int synsets = 0, pointers = 0;
    in >> lemma >> pos >> synsets >> pointers;
    std::string skip;
    for (int i = 0; i < pointers; ++i) in >> skip;
    int senseCount = 0, tagged = 0;
    in >> senseCount >> tagged;
    std::vector<unsigned> offsets;
    for (int i = 0; i < synsets; ++i) {
      unsigned off;
      if (in >> off) offsets.push_back(off);
    }
    e.m_index.emplace(lemma, std::move(offsets));
  }
  std::ifstream exc(dir + "/noun.exc");
  while (exc && std::getline(exc, line)) {
    std::istringstream in(line);
    std::string inflected, base;
    if (in >> inflected >> base) e.m_exceptions.emplace(inflected, base);
  }
  // data.noun: "offset lex ss_type w_cnt word lex_id ... p_cnt [ptr offset pos st]... | gloss"
  std::ifstream data(dir + "/data.noun");
  if (!data) return makeFileError(dir + "/data.noun", "cannot be read (install Debian's wordnet-base)");
  while (std::getline(data, line)) {
    if (line.empty() || line[0] == ' ') continue;
    const size_t bar = line.find(" | ");
    std::istringstream in(line.substr(0, bar));
    unsigned offset;
    std::string lex, type, wcntHex;
    in >> offset >> lex >> type >> wcntHex;
    const int wcnt = std::stoi(wcntHex, nullptr, 16);
    std::string skip;
    for (int i = 0; i < 2 * wcnt; ++i) in >> skip;
    int pcnt = 0;
    in >> pcnt;
    Synset s;
    s.lexFile = std::stoi(lex);
    for (int i = 0; i < pcnt; ++i) {
      std::string symbol, pos, st;
      unsigned target;
      in >> symbol >> target >> pos >> st;
      if (pos != "n") continue;
      if (symbol == "@" || symbol == "@i") s.hypernyms.push_back(target);
      else if (symbol == "#p" || symbol == "%p" || symbol == "#m" || symbol == "%m") s.related.push_back(target);
    }
    if (bar != std::string::npos) {
      std::string gloss = line.substr(bar + 3);
      const size_t semi = gloss.find(';');  // the definition, not the examples
      if (semi != std::string::npos) gloss.resize(semi);
      std::string word;
      for (char c : gloss + " ") {
        if (std::isalpha(static_cast<unsigned char>(c))) word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        else {
          if (word.size() > 2 && !stopWords().count(word)) s.glossWords.push_back(word);
          word.clear();
        }
      }
    }
    e.m_synsets.emplace(offset, std::move(s));
  }
  if (e.m_index.empty() || e.m_synsets.empty()) return makeFileError(dir, "holds no WordNet noun data");
  return e;
}

int WordNetEmbedding::depthOf(unsigned offset) const {
  auto it = m_synsets.find(offset);
  if (it == m_synsets.end()) return 0;
  if (it->second.depth >= 0) return it->second.depth;
  it->second.depth = 0;  // guards against cycles while computing
  int best = 0;
  for (unsigned h : it->second.hypernyms) best = std::max(best, depthOf(h) + 1);
  it->second.depth = best;
  return best;
}

double WordNetEmbedding::lexicalPrior(unsigned offset) const {
  // WordNet's lexicographer files of the things scenes show: animal, artifact, food, object, person, plant.
  auto it = m_synsets.find(offset);
  if (it == m_synsets.end()) return 0.3;
  switch (it->second.lexFile) {
    case 5: case 6: case 13: case 17: case 18: case 20: return 1.0;
    default: return 0.3;
  }
}

bool WordNetEmbedding::isPhysical(unsigned offset) const {
  constexpr unsigned kPhysicalObject = 2684;  // 00002684 object, physical_object (WordNet 3.0)
  std::deque<unsigned> queue{offset};
  std::set<unsigned> seen{offset};
  while (!queue.empty()) {
    const unsigned cur = queue.front();
    queue.pop_front();
    if (cur == kPhysicalObject) return true;
    auto it = m_synsets.find(cur);
    if (it == m_synsets.end()) continue;
    for (unsigned h : it->second.hypernyms)
      if (seen.insert(h).second) queue.push_back(h);
  }
  return false;
}

std::vector<unsigned> WordNetEmbedding::sensesOf(const std::string& word) const {
  std::string w = word;
  std::transform(w.begin(), w.end(), w.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const std::string& candidate : {w, m_exceptions.count(w) ? m_exceptions.at(w) : std::string(),
                                       w.ends_with("es") ? w.substr(0, w.size() - 2) : std::string(),
                                       w.ends_with("s") ? w.substr(0, w.size() - 1) : std::string()}) {
    if (candidate.empty()) continue;
    auto it = m_index.find(candidate);
    if (it != m_index.end()) return it->second;
  }
  return {};
}

std::vector<float> WordNetEmbedding::vector(const std::string& word, const WordNetEmbeddingOptions& o) const {
  const std::vector<unsigned> senses = sensesOf(word);
  if (senses.empty()) return {};
  std::vector<float> out(static_cast<size_t>(o.dim), 0.f);
  auto add = [&](const std::string& feature, double weight) {
    const std::vector<float> d = direction(feature, o.dim, o.seed);
    for (int k = 0; k < o.dim; ++k) out[static_cast<size_t>(k)] += static_cast<float>(weight * d[static_cast<size_t>(k)]);
  };
  // Class names name visible things: senses below "object, physical object" come first (cup the
  // vessel before cup the unit; mug the vessel before mug the face), in WordNet's frequency order.
  std::vector<unsigned> ordered;
  for (bool physical : {true, false})
    for (unsigned s : senses)
      if (isPhysical(s) == physical) ordered.push_back(s);
  for (size_t r = 0; r < ordered.size() && static_cast<int>(r) < o.senses; ++r) {
    const unsigned synset = ordered[r];
    const double senseWeight = lexicalPrior(synset) * (isPhysical(synset) ? 1.0 : 0.3) / static_cast<double>(r + 1);
    add("s" + std::to_string(synset), senseWeight);
    // Ancestors, nearest first; weight falls with distance and rises with the ancestor's specificity.
    std::deque<std::pair<unsigned, int>> queue{{synset, 0}};
    std::set<unsigned> seen{synset};
    while (!queue.empty()) {
      const auto [cur, dist] = queue.front();
      queue.pop_front();
      auto it = m_synsets.find(cur);
      if (it == m_synsets.end()) continue;
      for (unsigned h : it->second.hypernyms) {
        if (!seen.insert(h).second) continue;
        const double specificity = std::min(1.0, depthOf(h) / 7.0);
        add("s" + std::to_string(h), senseWeight * std::pow(0.85, dist) * specificity);
        queue.push_back({h, dist + 1});
      }
    }
    auto it = m_synsets.find(synset);
    if (it == m_synsets.end()) continue;
    for (unsigned rel : it->second.related) add("s" + std::to_string(rel), senseWeight * 0.3);
    for (const std::string& g : it->second.glossWords) add("w" + g, senseWeight * 0.08);
  }
  double norm = 0;
  for (float x : out) norm += static_cast<double>(x) * x;
  if (norm > 0)
    for (float& x : out) x = static_cast<float>(x / std::sqrt(norm));
  return out;
}

SemanticVectors WordNetEmbedding::build(const std::vector<Entry>& entries, const WordNetEmbeddingOptions& o,
                                        std::vector<std::string>* unknown) const {
  SemanticVectors out(o.dim);
  for (const Entry& entry : entries) {
    const std::string& name = entry.name;
    const std::vector<std::string> w = SemanticVectors::words(name);
    if (!entry.lemma.empty()) {
      if (auto v = vector(entry.lemma, o); !v.empty()) out.add(join(w, "_"), v);
      else if (unknown) unknown->push_back(name + " (= " + entry.lemma + ")");
      continue;
    }
    bool any = false;
    if (w.size() > 1) {
      const std::string collocation = join(w, "_");
      if (auto v = vector(collocation, o); !v.empty()) {
        out.add(collocation, v);
        any = true;
      }
    }
    bool allWords = true;
    for (const std::string& word : w) {
      if (out.find(word)) continue;
      if (auto v = vector(word, o); !v.empty()) out.add(word, v);
      else allWords = false;
    }
    if (!any && !allWords && unknown) unknown->push_back(name);
  }
  return out;
}

}  // namespace ogsgg
