#include "core/eval/metrics.h"

#include <algorithm>
#include <cmath>

#include "core/util/text.h"

namespace ogsgg {

MetricsAccumulator::MetricsAccumulator(int predicates, std::vector<int> Ks, int k, RecallDivisor divisor)
    : m_predicates(predicates), m_k(k), m_Ks(std::move(Ks)), m_divisor(divisor) {
  std::sort(m_Ks.begin(), m_Ks.end());
  m_perK.resize(m_Ks.size());
  for (PerK& p : m_perK) {
    p.predicateSum.assign(static_cast<size_t>(predicates), 0);
    p.predicateImages.assign(static_cast<size_t>(predicates), 0);
  }
}

void MetricsAccumulator::add(int objects, const std::vector<Triplet>& gt, const std::vector<bool>& zeroShot, const PostResult& ranked) {
  if (objects < 2 || gt.empty()) return;
  ++m_images;
  const bool hasZero = std::find(zeroShot.begin(), zeroShot.end(), true) != zeroShot.end();
  if (hasZero) ++m_zeroImages;

  // Flat per-image tables (reset after use): GT by triplet, counts per annotated pair.
  const size_t n = static_cast<size_t>(objects), P = static_cast<size_t>(m_predicates);
  thread_local std::vector<int> gtIndex;                       // (s*n + o)*P + p -> GT index, -1
  thread_local std::vector<int> pairGt, pairZeroGt, pairMatched, pairZeroMatched;  // s*n + o
  thread_local std::vector<int> predicateGt, predicateMatched;
  if (gtIndex.size() < n * n * P) gtIndex.resize(n * n * P, -1);
  for (auto* v : {&pairGt, &pairZeroGt, &pairMatched, &pairZeroMatched})
    if (v->size() < n * n) v->resize(n * n, 0);
  predicateGt.assign(P, 0);
  predicateMatched.assign(P, 0);
  auto tkey = [&](int s, int p, int o) { return (static_cast<size_t>(s) * n + static_cast<size_t>(o)) * P + static_cast<size_t>(p); };
  auto pkey = [&](int s, int o) { return static_cast<size_t>(s) * n + static_cast<size_t>(o); };
  for (size_t i = 0; i < gt.size(); ++i) {
    int& slot = gtIndex[tkey(gt[i].s, gt[i].p, gt[i].o)];
    if (slot >= 0) continue;  // a duplicate GT triplet counts once
    slot = static_cast<int>(i);
    ++pairGt[pkey(gt[i].s, gt[i].o)];
    if (hasZero && zeroShot[i]) ++pairZeroGt[pkey(gt[i].s, gt[i].o)];
    ++predicateGt[static_cast<size_t>(gt[i].p)];
  }
  double gtSize = 0, zeroSize = 0;
  for (const Triplet& t : gt) {  // each annotated pair once, capped at k
    const size_t pk = pkey(t.s, t.o);
    if (pairGt[pk] > 0) {
      gtSize += std::min(pairGt[pk], m_k);
      zeroSize += std::min(pairZeroGt[pk], m_k);
      pairGt[pk] = -pairGt[pk];  // mark as summed; restored below
    }
  }
  for (const Triplet& t : gt) pairGt[pkey(t.s, t.o)] = std::abs(pairGt[pkey(t.s, t.o)]);

  // Walk the ranking once; at each K boundary, score what was matched so far.
  double matched = 0, zeroMatched = 0;
  size_t kIndex = 0, counted = 0;
  auto close = [&](size_t idx) {
    const double K = m_Ks[idx];
    PerK& acc = m_perK[idx];
    const double div = m_divisor == RecallDivisor::MinKGt ? std::min(K, gtSize) : gtSize;
    acc.recallSum += div > 0 ? matched / div : 0;
    acc.imageRecall.push_back(div > 0 ? matched / div : 0);
    acc.matchedTotal += matched;
    acc.divisorTotal += div;
    if (hasZero) {
      const double zdiv = m_divisor == RecallDivisor::MinKGt ? std::min(K, zeroSize) : zeroSize;
      acc.zeroSum += zdiv > 0 ? zeroMatched / zdiv : 0;
      acc.zeroMatchedTotal += zeroMatched;
      acc.zeroDivisorTotal += zdiv;
    }
    for (size_t p = 0; p < P; ++p) {
      const int count = predicateGt[p];
      if (count == 0) {
        acc.imagePredicateRecall.push_back(std::nanf(""));
        continue;
      }
      const double pdiv = m_divisor == RecallDivisor::MinKGt ? std::min(K, static_cast<double>(count)) : count;
      acc.predicateSum[p] += predicateMatched[p] / pdiv;
      acc.imagePredicateRecall.push_back(static_cast<float>(predicateMatched[p] / pdiv));
      ++acc.predicateImages[p];
    }
  };
  for (const RankedTriplet& t : ranked.ranked) {
    if (ranked.counts(t)) {
      while (kIndex < m_Ks.size() && counted == static_cast<size_t>(m_Ks[kIndex])) close(kIndex++);
      if (kIndex == m_Ks.size()) break;
      ++counted;
    }
    const int gi = gtIndex[tkey(t.s, t.p, t.o)];
    if (gi < 0) continue;
    const size_t pk = pkey(t.s, t.o);
    if (pairMatched[pk] >= m_k) continue;  // a pair's matches count up to k, as its GT does
    ++pairMatched[pk];
    ++matched;
    ++predicateMatched[static_cast<size_t>(t.p)];
    if (hasZero && zeroShot[static_cast<size_t>(gi)] && pairZeroMatched[pk] < m_k) {
      ++pairZeroMatched[pk];
      ++zeroMatched;
    }
  }
  while (kIndex < m_Ks.size()) close(kIndex++);

  for (const Triplet& t : gt) {
    gtIndex[tkey(t.s, t.p, t.o)] = -1;
    const size_t pk = pkey(t.s, t.o);
    pairGt[pk] = pairZeroGt[pk] = pairMatched[pk] = pairZeroMatched[pk] = 0;
  }
}

void MetricsAccumulator::merge(const MetricsAccumulator& other) {
  m_images += other.m_images;
  m_zeroImages += other.m_zeroImages;
  for (size_t i = 0; i < m_perK.size(); ++i) {
    PerK& a = m_perK[i];
    const PerK& b = other.m_perK[i];
    a.recallSum += b.recallSum;
    a.zeroSum += b.zeroSum;
    a.matchedTotal += b.matchedTotal;
    a.divisorTotal += b.divisorTotal;
    a.zeroMatchedTotal += b.zeroMatchedTotal;
    a.zeroDivisorTotal += b.zeroDivisorTotal;
    for (size_t p = 0; p < a.predicateSum.size(); ++p) {
      a.predicateSum[p] += b.predicateSum[p];
      a.predicateImages[p] += b.predicateImages[p];
    }
    a.imageRecall.insert(a.imageRecall.end(), b.imageRecall.begin(), b.imageRecall.end());
    a.imagePredicateRecall.insert(a.imagePredicateRecall.end(), b.imagePredicateRecall.begin(), b.imagePredicateRecall.end());
  }
}

MetricValues MetricsAccumulator::values(int K) const {
  MetricValues v;
  const auto it = std::find(m_Ks.begin(), m_Ks.end(), K);
  if (it == m_Ks.end()) return v;
  const PerK& acc = m_perK[static_cast<size_t>(it - m_Ks.begin())];
  v.images = m_images;
  v.zeroShotImages = m_zeroImages;
  v.recall = m_images ? acc.recallSum / static_cast<double>(m_images) : 0;
  v.zeroShot = m_zeroImages ? acc.zeroSum / static_cast<double>(m_zeroImages) : 0;
  v.recallGlobal = acc.divisorTotal > 0 ? acc.matchedTotal / acc.divisorTotal : 0;
  v.zeroShotGlobal = acc.zeroDivisorTotal > 0 ? acc.zeroMatchedTotal / acc.zeroDivisorTotal : 0;
  double sum = 0;
  v.perPredicate.assign(static_cast<size_t>(m_predicates), std::nan(""));
  for (int p = 0; p < m_predicates; ++p) {
    if (acc.predicateImages[static_cast<size_t>(p)] == 0) continue;
    v.perPredicate[static_cast<size_t>(p)] = acc.predicateSum[static_cast<size_t>(p)] / static_cast<double>(acc.predicateImages[static_cast<size_t>(p)]);
    sum += v.perPredicate[static_cast<size_t>(p)];
  }
  v.meanRecall = m_predicates ? sum / m_predicates : 0;
  v.imageRecall = acc.imageRecall;
  v.imagePredicateRecall = acc.imagePredicateRecall;
  return v;
}

void TrainingTriplets::add(const std::string& s, const std::string& p, const std::string& o) {
  m_set.insert(matchKey(s) + '\x1f' + matchKey(p) + '\x1f' + matchKey(o));
}

bool TrainingTriplets::contains(const std::string& s, const std::string& p, const std::string& o) const {
  return m_set.count(matchKey(s) + '\x1f' + matchKey(p) + '\x1f' + matchKey(o)) > 0;
}

}  // namespace ogsgg
