#pragma once
// An ordered list of names (object classes or predicates); a name's id is its position.

#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace ogsgg {

class Vocabulary {
 public:
  Vocabulary() = default;
  explicit Vocabulary(std::vector<std::string> names);

  int size() const { return static_cast<int>(m_names.size()); }
  const std::string& name(int id) const { return m_names.at(static_cast<size_t>(id)); }
  const std::vector<std::string>& names() const { return m_names; }
  /** Exact-name lookup. */
  std::optional<int> find(const std::string& name) const;
  /** Adds a name (or returns the id it already has). */
  int add(const std::string& name);
  bool operator==(const Vocabulary& other) const { return m_names == other.m_names; }

 private:
  std::vector<std::string> m_names;
  std::unordered_map<std::string, int> m_index;
};

}  // namespace ogsgg
