#include "core/synth/world.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace ogsgg::synth {

void project(World& world) {
  for (Object3& o : world.objects) {
    const double zNear = std::max(0.5, o.z - o.d / 2);
    const double x1 = o.x - o.w / 2, x2 = o.x + o.w / 2, y1 = o.y, y2 = o.y + o.h;
    // The near face spans the widest horizontally; the top of the far face can show above it.
    const double zFar = o.z + o.d / 2;
    auto u = [](double x, double z) { return kWidth / 2.0 + kFocal * x / z; };
    auto v = [](double y, double z) { return kHorizonV + kFocal * (kCameraHeight - y) / z; };
    double left = std::min(u(x1, zNear), u(x1, zFar)), right = std::max(u(x2, zNear), u(x2, zFar));
    double top = std::min(v(y2, zNear), v(y2, zFar)), bottom = std::max(v(y1, zNear), v(y1, zFar));
    left = std::clamp(left, 0.0, double(kWidth));
    right = std::clamp(right, 0.0, double(kWidth));
    top = std::clamp(top, 0.0, double(kHeight));
    bottom = std::clamp(bottom, 0.0, double(kHeight));
    o.box = {std::round(left), std::round(top), std::round(right - left), std::round(bottom - top)};
    o.depth = std::hypot(o.x, o.z);
  }
  // Things resting on or held by another are drawn after it (nearer), whatever their centres say.
  for (Object3& o : world.objects) {
    const int parent = o.support >= 0 ? o.support : o.heldBy >= 0 ? o.heldBy : o.wornBy >= 0 ? o.wornBy : o.partOf;
    if (parent >= 0) o.depth = std::min(o.depth, world.objects[static_cast<size_t>(parent)].depth - 0.05);
  }
  // Visibility on a quarter-resolution owner buffer, painted far to near.
  const int W = kWidth / 4, H = kHeight / 4;
  std::vector<int> owner(static_cast<size_t>(W * H), -1);
  std::vector<size_t> order(world.objects.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return world.objects[a].depth > world.objects[b].depth; });
  for (size_t i : order) {
    const Box& b = world.objects[i].box;
    for (int y = static_cast<int>(b.y / 4); y < static_cast<int>((b.y + b.h) / 4) && y < H; ++y)
      for (int x = static_cast<int>(b.x / 4); x < static_cast<int>((b.x + b.w) / 4) && x < W; ++x) owner[static_cast<size_t>(y * W + x)] = static_cast<int>(i);
  }
  std::vector<int> shown(world.objects.size(), 0);
  for (int id : owner)
    if (id >= 0) ++shown[static_cast<size_t>(id)];
  for (size_t i = 0; i < world.objects.size(); ++i) {
    const Box& b = world.objects[i].box;
    const double area = std::max(1.0, std::floor(b.w / 4) * std::floor(b.h / 4));
    world.objects[i].visible = b.w < 4 || b.h < 4 ? 0.0 : std::min(1.0, shown[i] / area);
  }
}

}  // namespace ogsgg::synth
