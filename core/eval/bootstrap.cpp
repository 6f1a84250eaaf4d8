#include "core/eval/bootstrap.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>

namespace ogsgg {

ImageValues ImageValues::of(const MetricValues& v, int predicates) { return {v.imageRecall, v.imagePredicateRecall, predicates}; }

Result<ImageValues> meanOf(const std::vector<ImageValues>& arms) {
  if (arms.empty()) return makeError("no evaluations to average");
  ImageValues out = arms.front();
  for (size_t a = 1; a < arms.size(); ++a) {
    const ImageValues& v = arms[a];
    if (v.images() != out.images() || v.predicates != out.predicates || v.perPredicate.size() != out.perPredicate.size())
      return makeError("evaluations of different test sets cannot be averaged (" + std::to_string(v.images()) + " and " +
                       std::to_string(out.images()) + " images)");
    for (size_t i = 0; i < v.recall.size(); ++i) out.recall[i] += v.recall[i];
    for (size_t i = 0; i < v.perPredicate.size(); ++i) out.perPredicate[i] += v.perPredicate[i];  // NaN stays NaN: same GT
  }
  const double n = static_cast<double>(arms.size());
  for (double& x : out.recall) x /= n;
  for (float& x : out.perPredicate) x = static_cast<float>(x / n);
  return out;
}

double metricOf(const ImageValues& v, BootstrapMetric metric, const std::vector<size_t>& sample) {
  if (sample.empty()) return 0;
  if (metric == BootstrapMetric::Recall) {
    double sum = 0;
    for (size_t i : sample) sum += v.recall[i];
    return sum / static_cast<double>(sample.size());
  }
  const size_t P = static_cast<size_t>(v.predicates);
  if (P == 0) return 0;
  std::vector<double> sum(P, 0);
  std::vector<size_t> count(P, 0);
  for (size_t i : sample)
    for (size_t p = 0; p < P; ++p) {
      const float x = v.perPredicate[i * P + p];
      if (std::isnan(x)) continue;
      sum[p] += x;
      ++count[p];
    }
  double total = 0;
  for (size_t p = 0; p < P; ++p) total += count[p] ? sum[p] / static_cast<double>(count[p]) : 0;
  return total / static_cast<double>(P);
}

namespace {

// The q-quantile of sorted values, linear between order statistics.
double quantile(const std::vector<double>& sorted, double q) {
  const double at = q * static_cast<double>(sorted.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(at)), hi = std::min(sorted.size() - 1, lo + 1);
  return sorted[lo] + (at - static_cast<double>(lo)) * (sorted[hi] - sorted[lo]);
}

}  // namespace

Result<BootstrapInterval> pairedBootstrap(const ImageValues& a, const ImageValues& b, BootstrapMetric metric, int resamples, unsigned seed,
                                          double confidence) {
  if (a.images() != b.images() || a.predicates != b.predicates)
    return makeError("paired bootstrap: the two evaluations cover different images (" + std::to_string(a.images()) + " and " +
                     std::to_string(b.images()) + ")");
  if (a.images() == 0) return makeError("paired bootstrap: no evaluated images");
  if (resamples < 1) return makeError("paired bootstrap: at least one resample");
  if (!(confidence > 0 && confidence < 1)) return makeError("paired bootstrap: the confidence must lie in (0, 1)");
  const size_t n = a.images();
  std::vector<size_t> all(n);
  std::iota(all.begin(), all.end(), 0);
  BootstrapInterval out;
  out.resamples = resamples;
  out.difference = metricOf(b, metric, all) - metricOf(a, metric, all);
  std::mt19937 rng(seed);
  std::vector<double> diffs(static_cast<size_t>(resamples));
  std::vector<size_t> sample(n);
  for (double& d : diffs) {
    for (size_t& i : sample) i = static_cast<size_t>(rng() % n);  // modulo bias < n / 2^32: negligible, and portable
    d = metricOf(b, metric, sample) - metricOf(a, metric, sample);
  }
  std::sort(diffs.begin(), diffs.end());
  out.low = quantile(diffs, (1 - confidence) / 2);
  out.high = quantile(diffs, 1 - (1 - confidence) / 2);
  return out;
}

}  // namespace ogsgg
