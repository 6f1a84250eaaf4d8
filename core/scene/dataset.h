#pragma once
// A set of annotated images sharing one class and one predicate vocabulary.

#include <vector>

#include "core/scene/scene_graph.h"
#include "core/scene/vocabulary.h"

namespace ogsgg {

struct Dataset {
  Vocabulary classes;
  Vocabulary predicates;
  std::vector<SceneGraph> images;
};

}  // namespace ogsgg
