#include "core/curate/acquisition.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <tuple>

#include "core/curate/vocabulary_axioms.h"
#include "core/util/atomic_file.h"
#include "core/util/splitmix.h"
#include "core/util/text.h"

namespace ogsgg {

const char* acquisitionPolicyName(AcquisitionPolicy policy) {
  switch (policy) {
    case AcquisitionPolicy::Uncertainty: return "uncertainty";
    case AcquisitionPolicy::Entropy: return "entropy";
    case AcquisitionPolicy::Coverage: return "coverage";
    case AcquisitionPolicy::Disagreement: return "disagreement";
    case AcquisitionPolicy::Combined: return "combined";
    case AcquisitionPolicy::Random: return "random";
  }
  return "?";
}

Result<AcquisitionPolicy> parseAcquisitionPolicy(const std::string& name) {
  for (AcquisitionPolicy p : {AcquisitionPolicy::Uncertainty, AcquisitionPolicy::Entropy, AcquisitionPolicy::Coverage, AcquisitionPolicy::Disagreement,
                              AcquisitionPolicy::Combined, AcquisitionPolicy::Random})
    if (name == acquisitionPolicyName(p)) return p;
  return makeError("unknown policy \"" + printable(name, 40) + "\" (uncertainty, entropy, coverage, disagreement, combined, random)");
}

namespace {

// Each value's percentile rank in [0, 1] (ties share the mean rank).
std::vector<double> percentiles(const std::vector<double>& v) {
  std::vector<size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return v[a] < v[b]; });
  std::vector<double> out(v.size(), 0.5);
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    const double rank = order.size() > 1 ? 0.5 * static_cast<double>(i + j) / static_cast<double>(order.size() - 1) : 0.5;
    for (size_t k = i; k <= j; ++k) out[order[k]] = rank;
    i = j + 1;
  }
  return out;
}

}  // namespace

Result<std::vector<ImageAcquisition>> rankPool(const Dataset& pool, const ScoreSet& scores, const Dataset& annotated, const Ontology& ontology,
                                               const AcquisitionOptions& options) {
  const int P = pool.predicates.size();
  for (const SceneGraph& g : pool.images) {
    if (g.objects.size() < 2) continue;
    auto it = scores.images.find(g.id);
    if (it == scores.images.end() || it->second.objects() != static_cast<int>(g.objects.size()) || it->second.predicates() != P)
      return makeError("image " + printable(g.id, 80) + ": no score table of " + std::to_string(g.objects.size()) + " objects x " + std::to_string(P) +
                       " predicates");
  }
  const VocabularyAxioms axioms(ontology, pool.classes, pool.predicates, options.semantics);
  auto allowed = [&](int cs, int co, int p) { return !axioms.refuses(cs, co, p); };  // unknown to the ontology: never pruned
  // The annotated set's triplets by names, in the pool's ids (-1: a name the pool lacks, never predicted there).
  std::vector<int> classOf(static_cast<size_t>(annotated.classes.size()), -1), predicateOf(static_cast<size_t>(annotated.predicates.size()), -1);
  for (int c = 0; c < annotated.classes.size(); ++c)
    if (auto k = pool.classes.find(annotated.classes.name(c))) classOf[static_cast<size_t>(c)] = *k;
  for (int p = 0; p < annotated.predicates.size(); ++p)
    if (auto k = pool.predicates.find(annotated.predicates.name(p))) predicateOf[static_cast<size_t>(p)] = *k;
  std::map<std::tuple<int, int, int>, int> seen;
  for (const SceneGraph& g : annotated.images)
    for (const Triplet& t : g.triplets) {
      const int cs = classOf[static_cast<size_t>(g.objects[static_cast<size_t>(t.s)].cls)], co = classOf[static_cast<size_t>(g.objects[static_cast<size_t>(t.o)].cls)];
      const int p = predicateOf[static_cast<size_t>(t.p)];
      if (cs >= 0 && co >= 0 && p >= 0) ++seen[{cs, p, co}];
    }
  std::vector<ImageAcquisition> out(pool.images.size());
  const bool finished = parallelFor(pool.images.size(), options.run, [&](size_t i) {
    ImageAcquisition& a = out[i];
    a.image = i;
    const SceneGraph& g = pool.images[i];
    const int n = static_cast<int>(g.objects.size());
    if (n < 2) return;
    const ScoreTable& T = scores.images.at(g.id);
    struct PairView {
      float best;
      int row;
    };
    std::vector<PairView> pairs;
    for (int row = 0; row < T.rows(); ++row) {
      const auto [s, o] = ScoreTable::pairOf(row, n);
      float best = -INFINITY;
      for (int p = 0; p < P; ++p)
        if (const float v = T.at(row, p); std::isfinite(v) && allowed(g.objects[static_cast<size_t>(s)].cls, g.objects[static_cast<size_t>(o)].cls, p))
          best = std::max(best, v);
      if (std::isfinite(best)) pairs.push_back({best, row});
    }
    const size_t look = std::min(pairs.size(), static_cast<size_t>(std::max(1, options.pairs)));
    std::partial_sort(pairs.begin(), pairs.begin() + static_cast<std::ptrdiff_t>(look), pairs.end(),
                      [](const PairView& x, const PairView& y) { return x.best != y.best ? x.best > y.best : x.row < y.row; });
    if (look == 0) return;
    std::vector<double> soft(static_cast<size_t>(P));
    for (size_t k = 0; k < look; ++k) {
      const int row = pairs[k].row;
      const auto [s, o] = ScoreTable::pairOf(row, n);
      const int cs = g.objects[static_cast<size_t>(s)].cls, co = g.objects[static_cast<size_t>(o)].cls;
      // Softmax over every finite score (the raw network), and over the allowed ones.
      float top = -INFINITY;
      for (int p = 0; p < P; ++p)
        if (std::isfinite(T.at(row, p))) top = std::max(top, T.at(row, p));
      double all = 0, kept = 0;
      int allowedCount = 0, argmax = -1;
      for (int p = 0; p < P; ++p) {
        const float v = T.at(row, p);
        soft[static_cast<size_t>(p)] = 0;
        if (!std::isfinite(v)) continue;
        const double e = std::exp(static_cast<double>(v - top));
        all += e;
        if (allowed(cs, co, p)) {
          soft[static_cast<size_t>(p)] = e;
          kept += e;
          ++allowedCount;
          if (argmax < 0 || v > T.at(row, argmax)) argmax = p;
        }
      }
      double p1 = 0, p2 = 0, entropy = 0;
      for (int p = 0; p < P; ++p) {
        const double q = kept > 0 ? soft[static_cast<size_t>(p)] / kept : 0;
        if (q > p1) p2 = p1, p1 = q;
        else if (q > p2) p2 = q;
        if (q > 0) entropy -= q * std::log(q);
      }
      a.uncertainty += 1 - (p1 - p2);
      a.entropy += allowedCount > 1 ? entropy / std::log(static_cast<double>(allowedCount)) : 0;
      a.disagreement += all > 0 ? 1 - kept / all : 0;
      auto it = seen.find({cs, argmax, co});
      a.coverage += 1.0 / (1.0 + (it == seen.end() ? 0 : it->second));
    }
    const double m = static_cast<double>(look);
    a.uncertainty /= m, a.entropy /= m, a.disagreement /= m, a.coverage /= m;
  });
  if (!finished) return cancelledError("ranking");
  std::vector<double> u, c, d;
  for (const ImageAcquisition& a : out) u.push_back(a.uncertainty), c.push_back(a.coverage), d.push_back(a.disagreement);
  const std::vector<double> pu = percentiles(u), pc = percentiles(c), pd = percentiles(d);
  for (size_t i = 0; i < out.size(); ++i) {
    ImageAcquisition& a = out[i];
    switch (options.policy) {
      case AcquisitionPolicy::Uncertainty: a.score = a.uncertainty; break;
      case AcquisitionPolicy::Entropy: a.score = a.entropy; break;
      case AcquisitionPolicy::Coverage: a.score = a.coverage; break;
      case AcquisitionPolicy::Disagreement: a.score = a.disagreement; break;
      case AcquisitionPolicy::Combined: a.score = (pu[i] + pc[i] + pd[i]) / 3; break;
      case AcquisitionPolicy::Random: {
        uint64_t state = (static_cast<uint64_t>(options.seed) << 32) ^ i;
        a.score = splitmixUnit(state);
        break;
      }
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const ImageAcquisition& x, const ImageAcquisition& y) { return x.score > y.score; });
  return out;
}

Status writeRanking(const std::vector<ImageAcquisition>& ranking, const Dataset& pool, const std::string& path, size_t limit) {
  const size_t n = limit ? std::min(limit, ranking.size()) : ranking.size();
  std::string text;
  if (path.ends_with(".csv")) {
    text = "rank,image,score,uncertainty,entropy,coverage,disagreement\n";
    for (size_t r = 0; r < n; ++r) {
      const ImageAcquisition& a = ranking[r];
      char buf[160];
      std::snprintf(buf, sizeof buf, ",%.6f,%.6f,%.6f,%.6f,%.6f\n", a.score, a.uncertainty, a.entropy, a.coverage, a.disagreement);
      const std::string& id = pool.images[a.image].id;
      text += std::to_string(r + 1) + "," + (id.find_first_of(",\"\n") == std::string::npos ? id : "\"" + id + "\"") + buf;
    }
  } else {
    for (size_t r = 0; r < n; ++r) text += pool.images[ranking[r].image].id + "\n";
  }
  return writeFileAtomic(path, text);
}

}  // namespace ogsgg
