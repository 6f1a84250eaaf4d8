#pragma once
// Maximum-weight bipartite matching (the Hungarian method, O(n³)), and two annotators' boxes of one image matched
// on it: weight IoU where it reaches the threshold (and, class-aware, where the classes agree), no edge otherwise.

#include <vector>

#include "core/scene/scene_graph.h"

namespace ogsgg {

/** weights[i][j] ≥ 0 (0: no edge): the matching of largest total weight, as match[i] = j or −1; among equal totals
    the one the method reaches, which depends only on the input (deterministic). */
std::vector<int> maxWeightMatching(const std::vector<std::vector<double>>& weights);

struct BoxMatch {
  int a = -1, b = -1;  // object indices in the two images
  double iou = 0;
};

/** Pairs with IoU ≥ minIou (same class too when classAware; classes compared by index, so both images must use one
    vocabulary), largest total IoU first. */
std::vector<BoxMatch> matchBoxes(const std::vector<SceneObject>& a, const std::vector<SceneObject>& b, double minIou, bool classAware);

}  // namespace ogsgg
