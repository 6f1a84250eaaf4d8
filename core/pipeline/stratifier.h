#pragma once
// OG-SGG §3.2 stratified split of a multi-label dataset: tally the images of each predicate, give
// the images of the rarest predicate to that predicate's bucket and take them out of circulation,
// recount, repeat; then cut each bucket by the ratio. Deterministic for a seed.

#include <string>
#include <vector>

#include "core/scene/dataset.h"

namespace ogsgg {

struct SplitBucket {
  int predicate = -1;  // -1: images without triplets
  std::vector<size_t> images;  // indices into the input dataset
  size_t toSecond = 0;         // how many of them went to the second split
};

struct StratifiedSplit {
  Dataset first;   // e.g. train
  Dataset second;  // e.g. validation, ~ratio of each bucket
  std::vector<SplitBucket> buckets;
  size_t repairs = 0;  // images moved so that a predicate seen in >= 2 images is in both splits
};

/**
 * Each bucket of n images sends round(ratio * n) to the second split, at least 1 and at most n - 1
 * when n >= 2 (always within one image of ratio * n); then, where a predicate that occurs in two
 * or more images is missing from a split, an image is moved or swapped within its bucket, keeping
 * every bucket within one image of its ratio.
 */
StratifiedSplit stratifiedSplit(const Dataset& dataset, double ratio, unsigned seed);

}  // namespace ogsgg
