#pragma once
// OG-SGG §4.1 / DESIGN.md box masks: the box drawn at image resolution, reduced to S×S by taking the
// max over each cell's source pixels (a cell is 1 where the box touches it), row-major, values 0/1.

#include <vector>

#include "core/scene/scene_graph.h"

namespace ogsgg {

std::vector<float> boxMask(const Box& box, int imageWidth, int imageHeight, int size);

}  // namespace ogsgg
