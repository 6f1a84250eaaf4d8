#include "core/curate/box_matching.h"

#include <algorithm>
#include <limits>

#include "core/eval/detection_recall.h"

namespace ogsgg {

std::vector<int> maxWeightMatching(const std::vector<std::vector<double>>& weights) {
  const size_t rows = weights.size();
  size_t cols = 0;
  for (const auto& r : weights) cols = std::max(cols, r.size());
  std::vector<int> match(rows, -1);
  if (rows == 0 || cols == 0) return match;
  // A square problem of side n, minimising cost = max − weight (padding costs max: a padded pair is no edge).
  const size_t n = std::max(rows, cols);
  double top = 0;
  for (const auto& r : weights)
    for (double w : r) top = std::max(top, w);
  auto cost = [&](size_t i, size_t j) { return i < rows && j < weights[i].size() ? top - weights[i][j] : top; };
  // Potentials u (rows), v (columns); p[j]: the row matched to column j (1-based, 0 = none); way: the path.
  const double inf = std::numeric_limits<double>::infinity();
  std::vector<double> u(n + 1, 0), v(n + 1, 0);
  std::vector<size_t> p(n + 1, 0), way(n + 1, 0);
  for (size_t i = 1; i <= n; ++i) {
    p[0] = i;
    size_t j0 = 0;
    std::vector<double> minv(n + 1, inf);
    std::vector<char> used(n + 1, 0);
    do {
      used[j0] = 1;
      const size_t i0 = p[j0];
      double delta = inf;
      size_t j1 = 0;
      for (size_t j = 1; j <= n; ++j) {
        if (used[j]) continue;
        const double cur = cost(i0 - 1, j - 1) - u[i0] - v[j];
        if (cur < minv[j]) minv[j] = cur, way[j] = j0;
        if (minv[j] < delta) delta = minv[j], j1 = j;
      }
      for (size_t j = 0; j <= n; ++j) {
        if (used[j]) u[p[j]] += delta, v[j] -= delta;
        else minv[j] -= delta;
      }
      j0 = j1;
    } while (p[j0] != 0);
    do {
      const size_t j1 = way[j0];
      p[j0] = p[j1];
      j0 = j1;
    } while (j0 != 0);
  }
  for (size_t j = 1; j <= n; ++j) {
    const size_t i = p[j] - 1, c = j - 1;
    if (i < rows && c < weights[i].size() && weights[i][c] > 0) match[i] = static_cast<int>(c);
  }
  return match;
}

std::vector<BoxMatch> matchBoxes(const std::vector<SceneObject>& a, const std::vector<SceneObject>& b, double minIou, bool classAware) {
  std::vector<std::vector<double>> w(a.size(), std::vector<double>(b.size(), 0.0));
  bool any = false;
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = 0; j < b.size(); ++j) {
      if (classAware && a[i].cls != b[j].cls) continue;
      const double iou = intersectionOverUnion(a[i].box, b[j].box);
      // IoU 0 is no edge even at a threshold of 0: a weight of 0 is "not matched".
      if (iou >= minIou && iou > 0) w[i][j] = iou, any = true;
    }
  std::vector<BoxMatch> out;
  if (!any) return out;
  const std::vector<int> m = maxWeightMatching(w);
  for (size_t i = 0; i < m.size(); ++i)
    if (m[i] >= 0) out.push_back({static_cast<int>(i), m[i], w[i][static_cast<size_t>(m[i])]});
  return out;
}

}  // namespace ogsgg
