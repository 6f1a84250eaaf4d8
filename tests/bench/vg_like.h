#pragma once
// A deterministic dataset shaped like VG-SGG's training split: Visual Genome's 150 classes and 50
// predicates, ~11 objects and ~5.5 triplets per image, long-tailed class and predicate frequencies.

#include "core/scene/dataset.h"

namespace ogsgg::bench {

Dataset vgLikeDataset(size_t images, unsigned seed);

}  // namespace ogsgg::bench
