#pragma once
// Default word vectors built from Debian's WordNet (wordnet-base) with no download and no training:
// a WordNet-graph random-indexing embedding. A noun's vector is the weighted sum of seeded random
// 250-d directions, one per feature of its first senses: the synset itself, its hypernym ancestors
// (weighted by how specific they are, so "entity" adds almost nothing), its part/member holonyms and
// meronyms, and the content words of its gloss. Words sharing specific ancestors (chair, sofa: seat,
// furniture) end up close; unrelated ones (chair, apple) near orthogonal. Deterministic for a seed.

#include <string>
#include <unordered_map>
#include <vector>

#include "core/model/semantic_vectors.h"

namespace ogsgg {

struct WordNetEmbeddingOptions {
  int dim = 250;
  unsigned long long seed = 20221;
  int senses = 4;  // first senses used per word, weighted 1, 1/2, 1/3, ...
};

class WordNetEmbedding {
 public:
  /** Reads index.noun, data.noun and noun.exc from `wordnetDir` (e.g. /usr/share/wordnet). */
  static Result<WordNetEmbedding> load(const std::string& wordnetDir);

  /** The vector of a word or collocation ("walking_frame"); empty when WordNet has no such noun. */
  std::vector<float> vector(const std::string& word, const WordNetEmbeddingOptions& options) const;
  /** A name and, optionally, the WordNet lemma that stands for it ("walking frame" = "zimmer_frame"). */
  struct Entry {
    std::string name;
    std::string lemma;  // empty: the name itself
  };
  /** Vectors of every token of the names (whole names and single words) that WordNet knows; an entry
   *  with a lemma stores the lemma's vector under the name's own token. */
  SemanticVectors build(const std::vector<Entry>& entries, const WordNetEmbeddingOptions& options,
                        std::vector<std::string>* unknown = nullptr) const;

 private:
  struct Synset {
    std::vector<unsigned> hypernyms, related;
    std::vector<std::string> glossWords;
    int depth = -1;
    int lexFile = 0;
  };
  int depthOf(unsigned offset) const;
  bool isPhysical(unsigned offset) const;
  double lexicalPrior(unsigned offset) const;
  std::vector<unsigned> sensesOf(const std::string& word) const;

  std::unordered_map<std::string, std::vector<unsigned>> m_index;  // lemma -> synset offsets, by sense rank
  std::unordered_map<std::string, std::string> m_exceptions;       // irregular plurals -> base form
  mutable std::unordered_map<unsigned, Synset> m_synsets;
};

}  // namespace ogsgg
