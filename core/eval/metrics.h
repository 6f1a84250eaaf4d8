#pragma once
// OG-SGG §4.4 metrics for predicate detection, exactly as the paper states them (DESIGN.md):
//   graph constraint k: each pair's k best finite predicates are ranked (done by the PostProcessor);
//   R@K  = GT matches among the top K counted triplets / min(K, |GT|)   (or / |GT| with Divisor::Gt);
//          |GT| counts at most k predicates per annotated pair, and a pair's matches are capped the same way;
//   mR@K = per predicate p of an image's GT: matches of p / min(K, GT count of p); averaged per predicate
//          over the images that have it; summed over predicates and divided by P (absent ones add zero);
//   zR@K = R@K over GT triplets whose (subject class, predicate, object class) never occurs in training.
// Images with fewer than two objects or an empty GT set (zero-shot GT for zR@K) are skipped. Every
// metric also has its dataset-global variant: Σ matches / Σ divisors. Implied triplets accepted by
// the axioms level are matched; they count towards K only under ImpliedTriplets::Count.

#include <map>
#include <set>
#include <string>
#include <vector>

#include "core/eval/post_processor.h"

namespace ogsgg {

enum class RecallDivisor { MinKGt, Gt };

struct MetricValues {
  double recall = 0, meanRecall = 0, zeroShot = 0;  // in [0, 1]
  double recallGlobal = 0, zeroShotGlobal = 0;
  size_t images = 0, zeroShotImages = 0;            // images counted
  std::vector<double> perPredicate;                 // R@K of each predicate (NaN where no image has it)
  // Per counted image, in the order the images were added (for paired bootstrap, core/eval/bootstrap.h):
  std::vector<double> imageRecall;                  // the image's R@K
  std::vector<float> imagePredicateRecall;          // images x predicates: the image's R@K of p (NaN: p not in its GT)
};

/** Accumulates one (post level, k) evaluation over images, for every K at once. */
class MetricsAccumulator {
 public:
  MetricsAccumulator(int predicates, std::vector<int> Ks, int k, RecallDivisor divisor);

  /**
   * gt: the image's triplets (score columns as predicates); zeroShot[i] marks gt[i] as unseen in
   * training (may be empty: no zR@K); ranked: the post-processed ranking with at least max(K) counted.
   */
  void add(int objects, const std::vector<Triplet>& gt, const std::vector<bool>& zeroShot, const PostResult& ranked);
  MetricValues values(int K) const;
  /** Adds another accumulator's images (same predicates, Ks, k and divisor). */
  void merge(const MetricsAccumulator& other);
  const std::vector<int>& Ks() const { return m_Ks; }

 private:
  struct PerK {
    double recallSum = 0, zeroSum = 0;
    double matchedTotal = 0, divisorTotal = 0, zeroMatchedTotal = 0, zeroDivisorTotal = 0;
    std::vector<double> predicateSum;
    std::vector<size_t> predicateImages;
    std::vector<double> imageRecall;
    std::vector<float> imagePredicateRecall;
  };
  int m_predicates, m_k;
  std::vector<int> m_Ks;
  RecallDivisor m_divisor;
  std::vector<PerK> m_perK;
  size_t m_images = 0, m_zeroImages = 0;
};

/** The (subject class name, predicate name, object class name) triplets of a training set, by matching key. */
class TrainingTriplets {
 public:
  void add(const std::string& subjectClass, const std::string& predicate, const std::string& objectClass);
  bool contains(const std::string& subjectClass, const std::string& predicate, const std::string& objectClass) const;
  size_t size() const { return m_set.size(); }

 private:
  std::set<std::string> m_set;
};

}  // namespace ogsgg
