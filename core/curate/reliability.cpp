#include "core/curate/reliability.h"

#include <algorithm>
#include <map>
#include <numeric>

namespace ogsgg {

double& Coincidences::at(int c, int k) {
  const int need = std::max(c, k) + 1;
  if (need > m_side) {
    std::vector<double> grown(static_cast<size_t>(need) * static_cast<size_t>(need), 0.0);
    for (int i = 0; i < m_side; ++i)
      for (int j = 0; j < m_side; ++j) grown[static_cast<size_t>(i * need + j)] = m_o[static_cast<size_t>(i * m_side + j)];
    m_o = std::move(grown);
    m_side = need;
  }
  return m_o[static_cast<size_t>(c * m_side + k)];
}

void Coincidences::addUnit(const std::vector<int>& values) {
  const size_t m = values.size();
  if (m < 2) return;
  ++m_units;
  const double w = 1.0 / static_cast<double>(m - 1);
  for (size_t i = 0; i < m; ++i)
    for (size_t j = 0; j < m; ++j)
      if (i != j) at(values[i], values[j]) += w;
}

void Coincidences::addIdentical(int value, int m, double count) {
  if (m < 2 || count <= 0) return;
  m_units += static_cast<size_t>(count);
  at(value, value) += static_cast<double>(m) * count;  // m (m − 1) ordered pairs, each 1 / (m − 1)
}

void Coincidences::add(const Coincidences& other) {
  for (int c = 0; c < other.m_side; ++c)
    for (int k = 0; k < other.m_side; ++k)
      if (const double v = other.m_o[static_cast<size_t>(c * other.m_side + k)]; v != 0) at(c, k) += v;
  m_units += other.m_units;
}

Alpha Coincidences::alpha(const ValueDistance& distance) const {
  const auto delta = [&](int c, int k) { return distance ? distance(c, k) : (c == k ? 0.0 : 1.0); };
  std::vector<double> n_c(static_cast<size_t>(m_side), 0.0);
  double observed = 0;
  for (int c = 0; c < m_side; ++c)
    for (int k = 0; k < m_side; ++k) {
      const double v = m_o[static_cast<size_t>(c * m_side + k)];
      n_c[static_cast<size_t>(c)] += v;
      if (v != 0) observed += v * delta(c, k);
    }
  const double n = std::accumulate(n_c.begin(), n_c.end(), 0.0);
  Alpha a;
  a.pairable = n;
  a.units = m_units;
  double expected = 0;
  for (int c = 0; c < m_side; ++c)
    for (int k = 0; k < m_side; ++k)
      if (n_c[static_cast<size_t>(c)] != 0 && n_c[static_cast<size_t>(k)] != 0) expected += n_c[static_cast<size_t>(c)] * n_c[static_cast<size_t>(k)] * delta(c, k);
  if (n < 2 || expected <= 0) {
    a.alpha = observed > 0 ? 0.0 : 1.0;
    return a;
  }
  a.alpha = 1.0 - (n - 1) * observed / expected;
  return a;
}

Alpha krippendorffAlpha(const std::vector<CodedUnit>& units, const ValueDistance& distance) {
  Coincidences c;
  std::vector<int> values;
  for (const CodedUnit& u : units) {
    values.clear();
    for (const auto& v : u)
      if (v && *v >= 0) values.push_back(*v);  // a negative category is no value
    c.addUnit(values);
  }
  return c.alpha(distance);
}

double cohenKappa(const std::vector<std::pair<int, int>>& pairs) {
  if (pairs.empty()) return 1;
  std::map<int, double> first, second;
  double agree = 0;
  for (const auto& [a, b] : pairs) {
    first[a] += 1;
    second[b] += 1;
    agree += a == b;
  }
  const double n = static_cast<double>(pairs.size());
  double pe = 0;
  for (const auto& [c, count] : first)
    if (auto it = second.find(c); it != second.end()) pe += (count / n) * (it->second / n);
  const double po = agree / n;
  if (pe >= 1) return po >= 1 ? 1.0 : 0.0;
  return (po - pe) / (1 - pe);
}

std::optional<double> fleissKappa(const std::vector<std::vector<int>>& counts) {
  if (counts.empty()) return std::nullopt;
  const int r = std::accumulate(counts[0].begin(), counts[0].end(), 0);
  if (r < 2) return std::nullopt;
  const size_t categories = counts[0].size();
  std::vector<double> p(categories, 0);
  double meanP = 0;
  for (const auto& u : counts) {
    if (u.size() != categories || std::accumulate(u.begin(), u.end(), 0) != r) return std::nullopt;
    double agree = 0;
    for (size_t c = 0; c < categories; ++c) {
      p[c] += u[c];
      agree += static_cast<double>(u[c]) * (u[c] - 1);
    }
    meanP += agree / (static_cast<double>(r) * (r - 1));
  }
  const double N = static_cast<double>(counts.size());
  meanP /= N;
  double pe = 0;
  for (double& pc : p) {
    pc /= N * r;
    pe += pc * pc;
  }
  if (pe >= 1) return meanP >= 1 ? 1.0 : 0.0;
  return (meanP - pe) / (1 - pe);
}

}  // namespace ogsgg
