#include "core/model/box_mask.h"

#include <algorithm>
#include <cmath>

namespace ogsgg {

std::vector<float> boxMask(const Box& box, int W, int H, int S) {
  std::vector<float> mask(static_cast<size_t>(S) * static_cast<size_t>(S), 0.f);
  // An image with no pixels or a box that is not a number covers nothing (readers refuse both; this
  // keeps the arithmetic below defined whatever a caller passes).
  if (W <= 0 || H <= 0 || !std::isfinite(box.x + box.y + box.w + box.h) || box.w <= 0 || box.h <= 0) return mask;
  // Pixels the box covers (integer pixel grid, clamped), then the cells those pixels fall in. Clamped as
  // doubles first: converting a double outside int's range is undefined.
  auto pixel = [](double v, int size) { return static_cast<int>(std::clamp(v, -1.0, static_cast<double>(size))); };
  const int px0 = std::clamp(pixel(std::floor(box.x), W), 0, W - 1), px1 = std::clamp(pixel(std::ceil(box.x + box.w), W) - 1, 0, W - 1);
  const int py0 = std::clamp(pixel(std::floor(box.y), H), 0, H - 1), py1 = std::clamp(pixel(std::ceil(box.y + box.h), H) - 1, 0, H - 1);
  if (px1 < px0 || py1 < py0) return mask;
  // Cell c covers source pixels [c*W/S, (c+1)*W/S); when S > W a pixel spans several cells (nearest neighbour).
  auto cellRange = [S](int p0, int p1, int size) {
    const int c0 = static_cast<int>(static_cast<long long>(p0) * S / size);
    const int c1 = static_cast<int>((static_cast<long long>(p1 + 1) * S + size - 1) / size) - 1;
    return std::pair<int, int>{std::clamp(c0, 0, S - 1), std::clamp(c1, 0, S - 1)};
  };
  const auto [cx0, cx1] = cellRange(px0, px1, W);
  const auto [cy0, cy1] = cellRange(py0, py1, H);
  for (int y = cy0; y <= cy1; ++y)
    for (int x = cx0; x <= cx1; ++x) mask[static_cast<size_t>(y) * static_cast<size_t>(S) + static_cast<size_t>(x)] = 1.f;
  return mask;
}

}  // namespace ogsgg
