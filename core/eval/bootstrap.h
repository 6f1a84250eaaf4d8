#pragma once
// Paired bootstrap over test images (issue 20): is the difference between two evaluations of the same
// test set (a post-processing level against none, a training set against the unmodified one) larger
// than the choice of test images explains? Both arms are resampled with the same image indices
// (with replacement, `resamples` times); the interval is the percentile one of the resampled
// differences (treatment − baseline), the point estimate the difference on the whole set.

#include <vector>

#include "core/eval/metrics.h"
#include "core/util/result.h"

namespace ogsgg {

/** One arm's per-image values (MetricValues::imageRecall / imagePredicateRecall, possibly a mean over seeds). */
struct ImageValues {
  std::vector<double> recall;       // per image
  std::vector<float> perPredicate;  // images x predicates, NaN where the image's GT lacks the predicate
  int predicates = 0;

  static ImageValues of(const MetricValues& v, int predicates);
  size_t images() const { return recall.size(); }
};

/** The element-wise mean of several arms (the same images; e.g. one per seed). */
Result<ImageValues> meanOf(const std::vector<ImageValues>& arms);

enum class BootstrapMetric { Recall, MeanRecall };

/** R@K (mean over the sampled images) or mR@K (per predicate the mean over sampled images that have it, summed, / P). */
double metricOf(const ImageValues& v, BootstrapMetric metric, const std::vector<size_t>& sample);

struct BootstrapInterval {
  double difference = 0, low = 0, high = 0;  // treatment − baseline, and its 95% (by default) percentile interval
  int resamples = 0;
  bool excludesZero() const { return low > 0 || high < 0; }
};

/** Same seed, same interval, on every machine (the indices come from std::mt19937, fully specified). */
Result<BootstrapInterval> pairedBootstrap(const ImageValues& baseline, const ImageValues& treatment, BootstrapMetric metric, int resamples,
                                          unsigned seed, double confidence = 0.95);

}  // namespace ogsgg
