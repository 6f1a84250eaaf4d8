#include "core/pipeline/stratifier.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <set>

namespace ogsgg {
namespace {

std::vector<std::set<int>> predicatesPerImage(const Dataset& ds) {
  std::vector<std::set<int>> out(ds.images.size());
  for (size_t i = 0; i < ds.images.size(); ++i)
    for (const Triplet& t : ds.images[i].triplets) out[i].insert(t.p);
  return out;
}

}  // namespace

StratifiedSplit stratifiedSplit(const Dataset& dataset, double ratio, unsigned seed) {
  StratifiedSplit out;
  const auto preds = predicatesPerImage(dataset);
  const size_t nPred = static_cast<size_t>(dataset.predicates.size());
  std::vector<bool> placed(dataset.images.size(), false);

  // Buckets, rarest predicate first, recounting after each.
  for (;;) {
    std::vector<size_t> tally(nPred, 0);
    for (size_t i = 0; i < preds.size(); ++i)
      if (!placed[i])
        for (int p : preds[i]) ++tally[static_cast<size_t>(p)];
    int rarest = -1;
    for (size_t p = 0; p < nPred; ++p)
      if (tally[p] > 0 && (rarest < 0 || tally[p] < tally[static_cast<size_t>(rarest)])) rarest = static_cast<int>(p);
    if (rarest < 0) break;
    SplitBucket b;
    b.predicate = rarest;
    for (size_t i = 0; i < preds.size(); ++i)
      if (!placed[i] && preds[i].count(rarest)) {
        b.images.push_back(i);
        placed[i] = true;
      }
    out.buckets.push_back(std::move(b));
  }
  SplitBucket rest;  // images without triplets
  for (size_t i = 0; i < preds.size(); ++i)
    if (!placed[i]) rest.images.push_back(i);
  if (!rest.images.empty()) out.buckets.push_back(std::move(rest));

  // Cut each bucket: shuffled with the seed, the first k go to the second split.
  std::mt19937 rng(seed);
  std::vector<int> side(dataset.images.size(), 0);  // 0 first, 1 second
  std::vector<size_t> bucketOf(dataset.images.size(), 0);
  for (size_t b = 0; b < out.buckets.size(); ++b) {
    SplitBucket& bucket = out.buckets[b];
    std::shuffle(bucket.images.begin(), bucket.images.end(), rng);
    const size_t n = bucket.images.size();
    size_t k = static_cast<size_t>(std::llround(ratio * static_cast<double>(n)));
    if (n >= 2 && ratio > 0 && ratio < 1) k = std::clamp<size_t>(k, 1, n - 1);
    bucket.toSecond = k;
    for (size_t j = 0; j < n; ++j) {
      side[bucket.images[j]] = j < k ? 1 : 0;
      bucketOf[bucket.images[j]] = b;
    }
  }

  // Repair: a predicate of >= 2 images missing from one split gets an image moved (if the bucket may
  // change its count and stay within one image of its ratio) or swapped within its bucket.
  std::vector<std::array<size_t, 2>> presence(nPred, {0, 0});
  for (size_t i = 0; i < preds.size(); ++i)
    for (int p : preds[i]) ++presence[static_cast<size_t>(p)][static_cast<size_t>(side[i])];
  auto canLeave = [&](size_t image) {  // would moving it away empty a split of one of its predicates?
    for (int p : preds[image])
      if (presence[static_cast<size_t>(p)][static_cast<size_t>(side[image])] <= 1) return false;
    return true;
  };
  auto move = [&](size_t image) {
    for (int p : preds[image]) {
      --presence[static_cast<size_t>(p)][static_cast<size_t>(side[image])];
      ++presence[static_cast<size_t>(p)][static_cast<size_t>(1 - side[image])];
    }
    SplitBucket& b = out.buckets[bucketOf[image]];
    b.toSecond = side[image] == 1 ? b.toSecond - 1 : b.toSecond + 1;
    side[image] = 1 - side[image];
    ++out.repairs;
  };
  if (ratio > 0 && ratio < 1) {
    for (size_t p = 0; p < nPred; ++p) {
      for (int missing = 0; missing < 2; ++missing) {
        if (presence[p][static_cast<size_t>(missing)] > 0 || presence[p][static_cast<size_t>(1 - missing)] < 2) continue;
        bool fixed = false;
        for (size_t i = 0; i < preds.size() && !fixed; ++i) {
          if (side[i] == missing || !preds[i].count(static_cast<int>(p)) || !canLeave(i)) continue;
          SplitBucket& b = out.buckets[bucketOf[i]];
          const double want = ratio * static_cast<double>(b.images.size());
          const double after = static_cast<double>(missing == 1 ? b.toSecond + 1 : b.toSecond - 1);
          if (std::abs(after - want) < 1.0) {
            move(i);
            fixed = true;
            break;
          }
          // Swap with an image of the same bucket on the other side that may leave it.
          for (size_t j : b.images) {
            if (side[j] != missing || preds[j].count(static_cast<int>(p))) continue;
            move(i);
            if (canLeave(j)) {
              move(j);
              fixed = true;
              break;
            }
            move(i);  // undo
            out.repairs -= 2;
          }
        }
      }
    }
  }

  for (Dataset* d : {&out.first, &out.second}) {
    d->classes = dataset.classes;
    d->predicates = dataset.predicates;
  }
  for (size_t i = 0; i < dataset.images.size(); ++i) (side[i] ? out.second : out.first).images.push_back(dataset.images[i]);
  return out;
}

}  // namespace ogsgg
