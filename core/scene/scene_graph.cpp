#include "core/scene/scene_graph.h"

#include "core/scene/dataset.h"

#include <algorithm>
#include <cmath>

namespace ogsgg {

std::string boxProblem(const Box& b) {
  for (double v : {b.x, b.y, b.w, b.h})
    if (!std::isfinite(v)) return "box values must be finite numbers (not NaN or infinity)";
  for (double v : {b.x, b.y, b.w, b.h})
    if (std::abs(v) > kMaxCoordinate) return "box values must lie within ±1e9 pixels";
  if (b.w <= 0 || b.h <= 0) return "box width and height must be positive";
  return {};
}

bool SceneGraph::hasTriplet(const Triplet& t) const {
  return std::find(triplets.begin(), triplets.end(), t) != triplets.end();
}

bool SceneGraph::addTriplet(const Triplet& t) {
  if (hasTriplet(t)) return false;
  triplets.push_back(t);
  return true;
}

int objectNumber(const SceneGraph& image, int object) {
  const int cls = image.objects.at(static_cast<size_t>(object)).cls;
  int number = 0;
  for (int i = 0; i <= object; ++i)
    if (image.objects[static_cast<size_t>(i)].cls == cls) ++number;
  return number;
}

std::string objectLabel(const Vocabulary& classes, const SceneGraph& image, int object) {
  const int cls = image.objects.at(static_cast<size_t>(object)).cls;
  const std::string name = cls >= 0 && cls < classes.size() ? classes.name(cls) : "object";
  return name + " " + std::to_string(objectNumber(image, object));
}

void SceneGraph::removeObject(int object) {
  std::vector<Triplet> kept;
  for (Triplet t : triplets) {
    if (t.s == object || t.o == object) continue;
    if (t.s > object) --t.s;
    if (t.o > object) --t.o;
    kept.push_back(t);
  }
  triplets = std::move(kept);
  objects.erase(objects.begin() + object);
}

}  // namespace ogsgg
