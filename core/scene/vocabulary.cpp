#include "core/scene/vocabulary.h"

namespace ogsgg {

Vocabulary::Vocabulary(std::vector<std::string> names) {
  for (auto& n : names) add(n);
}

std::optional<int> Vocabulary::find(const std::string& name) const {
  auto it = m_index.find(name);
  if (it == m_index.end()) return std::nullopt;
  return it->second;
}

int Vocabulary::add(const std::string& name) {
  auto [it, inserted] = m_index.emplace(name, size());
  if (inserted) m_names.push_back(name);
  return it->second;
}

}  // namespace ogsgg
