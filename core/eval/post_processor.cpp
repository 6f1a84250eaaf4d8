#include "core/eval/post_processor.h"

#include <algorithm>
#include <cstring>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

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

const char* impliedName(ImpliedTriplets mode) {
  switch (mode) {
    case ImpliedTriplets::Free: return "free";
    case ImpliedTriplets::Count: return "count";
    case ImpliedTriplets::None: return "none";
  }
  return "?";
}

Result<ImpliedTriplets> parseImplied(const std::string& name) {
  if (name == "free") return ImpliedTriplets::Free;
  if (name == "count") return ImpliedTriplets::Count;
  if (name == "none") return ImpliedTriplets::None;
  return makeError("unknown implied-triplet mode \"" + name + "\" (free, count, none)");
}

int PostResult::counted() const {
  return static_cast<int>(std::count_if(ranked.begin(), ranked.end(), [this](const RankedTriplet& t) { return counts(t); }));
}

PostProcessor::PostProcessor(const Ontology& ontology, PostBinding binding, PostLevel level, ImpliedTriplets implied, Semantics semantics)
    : m_onto(ontology), m_binding(std::move(binding)), m_level(level), m_implied(implied), m_semantics(semantics) {
  std::vector<int> all(static_cast<size_t>(ontology.classCount()));
  std::iota(all.begin(), all.end(), 0);
  m_tensor = ConstraintTensor::build(ontology, all, semantics);
  const size_t columns = m_binding.columnProperty.size();
  m_atMostOne.assign(columns, {});
  if (semantics == Semantics::Restrictions)
    for (size_t c = 0; c < columns; ++c) {
      const int p = m_binding.columnProperty[c];
      if (p < 0) continue;
      const std::vector<RestrictionRule>& rules = ontology.restrictionRules();
      for (size_t k = 0; k < rules.size(); ++k) {
        if (rules[k].kind != RestrictionRule::Kind::AtMostOne) continue;
        if (RestrictionRule::has(rules[k].forward, p)) m_atMostOne[c].push_back({static_cast<int>(k), true});
        if (RestrictionRule::has(rules[k].backward, p)) m_atMostOne[c].push_back({static_cast<int>(k), false});
      }
    }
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

std::string PostProcessor::constraintReason(int sClass, int oClass, int column) const {
  return m_tensor.explain(m_onto, sClass, oClass, m_binding.columnProperty[static_cast<size_t>(column)]);  // over every class: positions are classes
}

void PostProcessor::run(const SceneGraph& image, const ScoreTable& scores, int k, int limit, PostResult& out, bool explain) const {
  out.ranked.clear();
  out.pruned.clear();
  out.impliedCount = m_level == PostLevel::Axioms && m_implied == ImpliedTriplets::Count;
  const int n = static_cast<int>(image.objects.size());
  if (n < 2 || scores.objects() != n) return;
  const int P = scores.predicates();
  thread_local std::vector<int> cls;
  cls.resize(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int c = image.objects[static_cast<size_t>(i)].cls;
    cls[static_cast<size_t>(i)] = c >= 0 && c < static_cast<int>(m_binding.classOf.size()) ? m_binding.classOf[static_cast<size_t>(c)] : -1;
  }

  // Candidates: each pair's k best finite (and, from "constraints" up, allowed) scores, as one sortable
  // key each: the score's bits flipped so that ascending keys are descending scores, then the pair's
  // row and the column (the deterministic tie order).
  if (scores.rows() >= (1 << 23) || P >= 256) throw std::length_error("PostProcessor: at most 2^23 pairs and 255 predicates");
  auto keyOf = [](float score, int row, int p) {
    if (score == 0.0f) score = 0.0f;  // -0 and +0 are one score
    uint32_t bits;
    std::memcpy(&bits, &score, 4);
    const uint32_t ascending = (bits & 0x80000000u) ? ~bits : (bits | 0x80000000u);  // order-preserving
    return (static_cast<uint64_t>(~ascending) << 32) | (static_cast<uint64_t>(row) << 8) | static_cast<uint64_t>(p);
  };
  thread_local std::vector<uint64_t> candidates, pairBest;
  candidates.clear();
  const bool useC = m_level != PostLevel::None;
  const int perPair = std::max(k, 0);
  candidates.reserve(static_cast<size_t>(scores.rows()) * static_cast<size_t>(std::min(perPair, P)));
  thread_local std::vector<uint64_t> rowBits;
  rowBits.assign(m_tensor.rowWordCount(), 0);
  int row = 0;
  for (int s = 0; s < n; ++s) {
    for (int o = 0; o < n; ++o) {
      if (o == s) continue;
      const int sc = cls[static_cast<size_t>(s)], oc = cls[static_cast<size_t>(o)];
      const bool checkC = useC && sc >= 0 && oc >= 0;
      // The pair's C row, computed once (restrictions make each cell a search); a column without a property is never pruned.
      if (checkC)
        for (size_t w = 0; w < rowBits.size(); ++w) rowBits[w] = m_tensor.rowWord(sc, oc, w);
      auto allowedHere = [&](int column) {
        const int q = m_binding.columnProperty[static_cast<size_t>(column)];
        return q < 0 || ((rowBits[static_cast<size_t>(q) >> 6] >> (q & 63)) & 1u) != 0;
      };
      const float* rowScores = &scores.data()[static_cast<size_t>(row) * static_cast<size_t>(P)];
      // Calls take(key) for each finite, allowed score of the pair; records the C-pruned ones.
      auto forEachScore = [&](auto&& take) {
        for (int p = 0; p < P; ++p) {
          const float v = rowScores[p];
          if (!std::isfinite(v)) continue;
          if (checkC && !allowedHere(p)) {
            if (explain) out.pruned.push_back({s, p, o, v, constraintReason(sc, oc, p), std::nullopt});
            continue;
          }
          take(keyOf(v, row, p));
        }
      };
      if (perPair == 1) {  // the common graph constraint: one best per pair, no sorting
        uint64_t best = UINT64_MAX;
        forEachScore([&](uint64_t key) { best = std::min(best, key); });
        if (best != UINT64_MAX) candidates.push_back(best);
      } else {
        pairBest.clear();
        forEachScore([&](uint64_t key) { pairBest.push_back(key); });
        if (static_cast<int>(pairBest.size()) > perPair) {
          std::nth_element(pairBest.begin(), pairBest.begin() + perPair, pairBest.end());
          pairBest.resize(static_cast<size_t>(perPair));
        }
        candidates.insert(candidates.end(), pairBest.begin(), pairBest.end());
      }
      ++row;
    }
  }
  struct Candidate {
    float score;
    int row, p;
  };
  auto decode = [&](uint64_t key) {
    const int row = static_cast<int>((key >> 8) & 0xFFFFFF), p = static_cast<int>(key & 0xFF);
    return Candidate{scores.at(row, p), row, p};
  };
  const size_t want = limit > 0 ? static_cast<size_t>(limit) : candidates.size();
  // Sorts the best `count` candidates from `from` on into place (the rest stay unordered after them).
  auto sortBest = [&](size_t from, size_t count) {
    const size_t end = std::min(candidates.size(), from + count);
    if (end < candidates.size())
      std::nth_element(candidates.begin() + static_cast<std::ptrdiff_t>(from), candidates.begin() + static_cast<std::ptrdiff_t>(end), candidates.end());
    std::sort(candidates.begin() + static_cast<std::ptrdiff_t>(from), candidates.begin() + static_cast<std::ptrdiff_t>(end));
    return end;
  };
  if (m_level != PostLevel::Axioms) {
    const size_t take = sortBest(0, want);
    out.ranked.reserve(take);
    for (size_t i = 0; i < take; ++i) {
      const Candidate c = decode(candidates[i]);
      const auto [s, o] = ScoreTable::pairOf(c.row, n);
      out.ranked.push_back({s, c.p, o, c.score, false});
    }
    return;
  }

  // Axiom walk, best first; candidates are sorted in batches, as culls may need more than `want`.
  const size_t columns = static_cast<size_t>(P);
  thread_local std::vector<int> subjectTaken, objectTaken;  // (object * P + column) -> index into out.ranked, or -1
  thread_local std::vector<int> acceptedAt;                 // (s * n + o) * P + column -> index into out.ranked, or -1
  subjectTaken.assign(static_cast<size_t>(n) * columns, -1);
  objectTaken.assign(static_cast<size_t>(n) * columns, -1);
  acceptedAt.assign(static_cast<size_t>(n) * static_cast<size_t>(n) * columns, -1);
  auto key = [&](int s, int p, int o) { return (static_cast<size_t>(s) * static_cast<size_t>(n) + static_cast<size_t>(o)) * columns + static_cast<size_t>(p); };
  // ≤ 1 class restrictions: (rule, anchor object) -> the accepted triplet that gave it its one other end.
  thread_local std::unordered_map<uint64_t, std::pair<int, int>> oneTaken;  // -> (other end, index into out.ranked)
  oneTaken.clear();
  const std::vector<RestrictionRule>& rules = m_onto.restrictionRules();
  // Calls f(rule key, other end) for each ≤ 1 rule that counts triplet (s, column, o).
  auto forEachAtMostOne = [&](int s, int column, int o, auto&& f) {
    for (const AtMostOne& a : m_atMostOne[static_cast<size_t>(column)]) {
      const int anchor = a.anchorIsSubject ? s : o, other = a.anchorIsSubject ? o : s;
      const int ac = cls[static_cast<size_t>(anchor)], oc = cls[static_cast<size_t>(other)];
      const RestrictionRule& rule = rules[static_cast<size_t>(a.rule)];
      if (ac < 0 || oc < 0 || !m_onto.isSubClassOf(ac, rule.cls) || !m_onto.ruleAdmits(rule, oc)) continue;
      if (!f((static_cast<uint64_t>(a.rule) << 32) | static_cast<uint32_t>(anchor), other, a.rule)) return;
    }
  };
  auto accept = [&](int s, int p, int o, float score, bool implied) {
    const int at = static_cast<int>(out.ranked.size());
    forEachAtMostOne(s, p, o, [&](uint64_t k, int other, int) {
      oneTaken.emplace(k, std::make_pair(other, at));
      return true;
    });
    acceptedAt[key(s, p, o)] = at;
    out.ranked.push_back({s, p, o, score, implied});
    int& subj = subjectTaken[static_cast<size_t>(s) * columns + static_cast<size_t>(p)];
    if (subj < 0) subj = at;
    int& obj = objectTaken[static_cast<size_t>(o) * columns + static_cast<size_t>(p)];
    if (obj < 0) obj = at;
  };
  size_t counted = 0, sorted = sortBest(0, want + want / 2 + 8);
  for (size_t i = 0; i < candidates.size() && counted < want; ++i) {
    if (i == sorted) sorted = sortBest(sorted, want);
    const Candidate c = decode(candidates[i]);
    const auto [s, o] = ScoreTable::pairOf(c.row, n);
    const int p = c.p;
    if (acceptedAt[key(s, p, o)] >= 0) continue;  // already accepted as an implied triplet
    const size_t col = static_cast<size_t>(p);
    int conflict = -1;
    const char* rule = nullptr;
    if (m_functional[col] && subjectTaken[static_cast<size_t>(s) * columns + col] >= 0) {
      conflict = subjectTaken[static_cast<size_t>(s) * columns + col];
      rule = " is functional";
    } else if (m_inverseFunctional[col] && objectTaken[static_cast<size_t>(o) * columns + col] >= 0) {
      conflict = objectTaken[static_cast<size_t>(o) * columns + col];
      rule = " is inverse functional";
    } else if (m_asymmetric[col] && acceptedAt[key(o, p, s)] >= 0) {
      conflict = acceptedAt[key(o, p, s)];
      rule = " is asymmetric";
    }
    int oneRule = -1;
    if (conflict < 0 && !m_atMostOne[col].empty())
      forEachAtMostOne(s, p, o, [&](uint64_t k, int other, int ruleIndex) {
        auto it = oneTaken.find(k);
        if (it == oneTaken.end() || it->second.first == other) return true;  // none yet, or the same other end
        conflict = it->second.second;
        oneRule = ruleIndex;
        return false;
      });
    if (conflict >= 0) {
      if (explain)
        out.pruned.push_back({s, p, o, c.score,
                              oneRule >= 0 ? "at most one: " + m_onto.describe(rules[static_cast<size_t>(oneRule)])
                                           : m_onto.property(m_binding.columnProperty[col]).label + rule,
                              out.ranked[static_cast<size_t>(conflict)]});
      continue;
    }
    accept(s, p, o, c.score, false);
    ++counted;
    const int implied = m_impliedColumn[col];
    if (implied < 0 || m_implied == ImpliedTriplets::None || acceptedAt[key(o, implied, s)] >= 0) continue;
    if (m_implied == ImpliedTriplets::Count) {
      if (counted >= want) continue;  // it would take a place beyond the limit
      ++counted;
    }
    accept(o, implied, s, c.score, true);
  }
}

}  // namespace ogsgg
