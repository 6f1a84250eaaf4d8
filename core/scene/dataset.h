#pragma once
// A set of annotated images sharing one class and one predicate vocabulary.

#include <string>
#include <vector>

#include "core/scene/scene_graph.h"
#include "core/scene/vocabulary.h"

namespace ogsgg {

struct Dataset {
  Vocabulary classes;
  Vocabulary predicates;
  std::vector<SceneGraph> images;
};

/** "chair 2": the object's class name and its number among the image's objects of that class (1-based). */
std::string objectLabel(const Vocabulary& classes, const SceneGraph& image, int object);

}  // namespace ogsgg
