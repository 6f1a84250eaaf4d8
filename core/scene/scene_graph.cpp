#include "core/scene/scene_graph.h"

#include <algorithm>

namespace ogsgg {

bool SceneGraph::hasTriplet(const Triplet& t) const {
  return std::find(triplets.begin(), triplets.end(), t) != triplets.end();
}

bool SceneGraph::addTriplet(const Triplet& t) {
  if (hasTriplet(t)) return false;
  triplets.push_back(t);
  return true;
}

}  // namespace ogsgg
