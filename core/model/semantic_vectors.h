#pragma once
// OG-SGG §3.1: object classes reach the networks only as dense word vectors. SemanticVectors reads the
// embedding files users already have (word2vec / GloVe / fastText text .vec, with or without the
// "count dim" header, and word2vec binary) and looks class names up as the paper does.

#include <string>
#include <unordered_map>
#include <vector>

#include "core/util/result.h"

namespace ogsgg {

class SemanticVectors {
 public:
  SemanticVectors() = default;
  explicit SemanticVectors(int dim) : m_dim(dim) {}

  /** By content: word2vec binary if the first line is "N D" and the data that follows is binary; else text. */
  static Result<SemanticVectors> load(const std::string& path);

  int dim() const { return m_dim; }
  size_t size() const { return m_words.size(); }
  /** The stored vector of an exact token, or nullptr. */
  const float* find(const std::string& token) const;
  void add(const std::string& token, const std::vector<float>& vector);

  /** Tokens a class name is looked up by: "WalkingFrame" / "walking_frame" -> {"walking", "frame"}. */
  static std::vector<std::string> words(const std::string& name);

  struct Lookup {
    std::vector<float> vector;            // dim() values; zeros when nothing matched
    std::vector<std::string> missing;     // words of the name with no vector
    bool found() const { return !vector.empty() && missing.empty(); }
  };
  /**
   * The whole name as one token first ("walking_frame", then "walkingframe"), else the mean of its
   * words' vectors (multi-word names averaged, as the paper's code does); optionally L2-normalised.
   */
  Lookup lookup(const std::string& name, bool normalize = false) const;
  /** Names (by name) that lookup() cannot fully cover. */
  std::vector<std::string> missing(const std::vector<std::string>& names) const;

  /** Writes the vectors needed for `names` (whole-name tokens and words) as a text .vec with header. */
  Status writeSubset(const std::vector<std::string>& names, const std::string& path) const;
  /** Writes every vector, text (with header) or word2vec binary. */
  Status write(const std::string& path, bool binary = false) const;

 private:
  int m_dim = 0;
  std::vector<std::string> m_words;
  std::vector<float> m_data;
  std::unordered_map<std::string, size_t> m_index;
};

}  // namespace ogsgg
