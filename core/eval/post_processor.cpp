#include "core/eval/post_processor.h"

#include <algorithm>
#include <numeric>
#include <unordered_set>

namespace ogsgg {

const char* postLevelName(PostLevel level) {
  switch (level) {
    case PostLevel::None: return "none";
    case PostLevel::Constraints: return "constraints";
    case PostLevel::Axioms: return "axioms";
  }
  return "?";
}

Result<PostLevel> parsePostLevel(const std::string& name) {
  if (name == "none") return PostLevel::None;
  if (name == "constraints") return PostLevel::Constraints;
  if (name == "axioms") return PostLevel::Axioms;
  return makeError("unknown post-processing level \"" + name + "\" (none, constraints, axioms)");
}

int PostResult::counted() const {
  return static_cast<int>(std::count_if(ranked.begin(), ranked.end(), [](const RankedTriplet& t) { return !t.implied; }));
}

PostProcessor::PostProcessor(const Ontology& ontology, PostBinding binding, PostLevel level)
    : m_onto(ontology), m_binding(std::move(binding)), m_level(level) {
  std::vector<int> all(static_cast<size_t>(ontology.classCount()));
  std::iota(all.begin(), all.end(), 0);
  m_tensor = ConstraintTensor::build(ontology, all);
  const size_t columns = m_binding.columnProperty.size();
  m_functional.assign(columns, 0);
  m_inverseFunctional.assign(columns, 0);
  m_asymmetric.assign(columns, 0);
  m_impliedColumn.assign(columns, -1);
  for (size_t c = 0; c < columns; ++c) {
    const int p = m_binding.columnProperty[c];
    if (p < 0) continue;
    const ObjectProperty& prop = ontology.property(p);
    m_functional[c] = prop.has(Characteristic::Functional);
    m_inverseFunctional[c] = prop.has(Characteristic::InverseFunctional);
    m_asymmetric[c] = prop.has(Characteristic::Asymmetric);
    if (prop.has(Characteristic::Symmetric)) m_impliedColumn[c] = static_cast<int>(c);
    for (int q : prop.inverses) {
      const int col = q < static_cast<int>(m_binding.columnOf.size()) ? m_binding.columnOf[static_cast<size_t>(q)] : -1;
      if (col >= 0) {
        m_impliedColumn[c] = col;
        break;
      }
    }
  }
}

bool PostProcessor::allowed(int sClass, int oClass, int column) const {
  const int p = m_binding.columnProperty[static_cast<size_t>(column)];
  if (p < 0 || sClass < 0 || oClass < 0) return true;
  return m_tensor.allowed(sClass, oClass, p);
}

std::string PostProcessor::constraintReason(int sClass, int oClass, int column) const {
  const ObjectProperty& p = m_onto.property(m_binding.columnProperty[static_cast<size_t>(column)]);
  if (!m_onto.satisfiesAll(sClass, p.domains))
    return "the domain of " + p.label + " is " + m_onto.describe(p.domains) + "; the subject is a " + m_onto.cls(sClass).label;
  return "the range of " + p.label + " is " + m_onto.describe(p.ranges) + "; the object is a " + m_onto.cls(oClass).label;
}

void PostProcessor::run(const SceneGraph& image, const ScoreTable& scores, int k, int limit, PostResult& out, bool explain) const {
  out.ranked.clear();
  out.pruned.clear();
  const int n = static_cast<int>(image.objects.size());
  if (n < 2 || scores.objects() != n) return;
  const int P = scores.predicates();
  auto ontoClass = [&](int obj) {
    const int c = image.objects[static_cast<size_t>(obj)].cls;
    return c >= 0 && c < static_cast<int>(m_binding.classOf.size()) ? m_binding.classOf[static_cast<size_t>(c)] : -1;
  };
  std::vector<int> cls(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) cls[static_cast<size_t>(i)] = ontoClass(i);

  // Candidates: each pair's k best finite (and, from "constraints" up, allowed) scores.
  struct Candidate {
    float score;
    int row, p;
  };
  thread_local std::vector<Candidate> candidates;
  thread_local std::vector<Candidate> pairBest;
  candidates.clear();
  const bool useC = m_level != PostLevel::None;
  for (int row = 0; row < scores.rows(); ++row) {
    const auto [s, o] = ScoreTable::pairOf(row, n);
    pairBest.clear();
    for (int p = 0; p < P; ++p) {
      const float v = scores.at(row, p);
      if (!std::isfinite(v)) continue;
      if (useC && !allowed(cls[static_cast<size_t>(s)], cls[static_cast<size_t>(o)], p)) {
        if (explain) out.pruned.push_back({s, p, o, v, constraintReason(cls[static_cast<size_t>(s)], cls[static_cast<size_t>(o)], p), std::nullopt});
        continue;
      }
      pairBest.push_back({v, row, p});
    }
    const size_t keep = std::min(pairBest.size(), static_cast<size_t>(std::max(k, 0)));
    std::partial_sort(pairBest.begin(), pairBest.begin() + static_cast<std::ptrdiff_t>(keep), pairBest.end(),
                      [](const Candidate& a, const Candidate& b) { return a.score > b.score || (a.score == b.score && a.p < b.p); });
    candidates.insert(candidates.end(), pairBest.begin(), pairBest.begin() + static_cast<std::ptrdiff_t>(keep));
  }
  auto better = [](const Candidate& a, const Candidate& b) {
    if (a.score != b.score) return a.score > b.score;
    if (a.row != b.row) return a.row < b.row;
    return a.p < b.p;
  };
  const size_t want = limit > 0 ? static_cast<size_t>(limit) : candidates.size();
  if (m_level != PostLevel::Axioms) {
    const size_t take = std::min(want, candidates.size());
    std::partial_sort(candidates.begin(), candidates.begin() + static_cast<std::ptrdiff_t>(take), candidates.end(), better);
    out.ranked.reserve(take);
    for (size_t i = 0; i < take; ++i) {
      const auto [s, o] = ScoreTable::pairOf(candidates[i].row, n);
      out.ranked.push_back({s, candidates[i].p, o, candidates[i].score, false});
    }
    return;
  }

  // Axiom walk, best first.
  std::sort(candidates.begin(), candidates.end(), better);
  const size_t columns = static_cast<size_t>(P);
  thread_local std::vector<int> subjectTaken, objectTaken;  // (object * P + column) -> index into out.ranked, or -1
  subjectTaken.assign(static_cast<size_t>(n) * columns, -1);
  objectTaken.assign(static_cast<size_t>(n) * columns, -1);
  thread_local std::unordered_set<uint64_t> accepted;
  accepted.clear();
  auto key = [&](int s, int p, int o) { return (static_cast<uint64_t>(s) * static_cast<uint64_t>(n) + static_cast<uint64_t>(o)) * columns + static_cast<uint64_t>(p); };
  auto accept = [&](int s, int p, int o, float score, bool implied) {
    accepted.insert(key(s, p, o));
    const int at = static_cast<int>(out.ranked.size());
    out.ranked.push_back({s, p, o, score, implied});
    int& subj = subjectTaken[static_cast<size_t>(s) * columns + static_cast<size_t>(p)];
    if (subj < 0) subj = at;
    int& obj = objectTaken[static_cast<size_t>(o) * columns + static_cast<size_t>(p)];
    if (obj < 0) obj = at;
  };
  size_t counted = 0;
  for (const Candidate& c : candidates) {
    if (counted >= want) break;
    const auto [s, o] = ScoreTable::pairOf(c.row, n);
    const int p = c.p;
    if (accepted.count(key(s, p, o))) continue;  // already accepted as an implied triplet
    const size_t col = static_cast<size_t>(p);
    int conflict = -1;
    std::string axiom;
    if (m_functional[col] && subjectTaken[static_cast<size_t>(s) * columns + col] >= 0) {
      conflict = subjectTaken[static_cast<size_t>(s) * columns + col];
      axiom = m_onto.property(m_binding.columnProperty[col]).label + " is functional";
    } else if (m_inverseFunctional[col] && objectTaken[static_cast<size_t>(o) * columns + col] >= 0) {
      conflict = objectTaken[static_cast<size_t>(o) * columns + col];
      axiom = m_onto.property(m_binding.columnProperty[col]).label + " is inverse functional";
    } else if (m_asymmetric[col] && accepted.count(key(o, p, s))) {
      for (size_t i = 0; i < out.ranked.size(); ++i)
        if (out.ranked[i].s == o && out.ranked[i].o == s && out.ranked[i].p == p) conflict = static_cast<int>(i);
      axiom = m_onto.property(m_binding.columnProperty[col]).label + " is asymmetric";
    }
    if (conflict >= 0) {
      if (explain) out.pruned.push_back({s, p, o, c.score, axiom, out.ranked[static_cast<size_t>(conflict)]});
      continue;
    }
    accept(s, p, o, c.score, false);
    ++counted;
    const int implied = m_impliedColumn[col];
    if (implied >= 0 && !accepted.count(key(o, implied, s))) accept(o, implied, s, c.score, true);
  }
}

}  // namespace ogsgg
