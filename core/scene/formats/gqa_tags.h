#pragma once
// GQA scene-graph JSON ({"<image id>": {"width", "height", "location", "weather", "objects", ...}}),
// read only for its per-image tags: every string-valued field of an image (location, weather).

#include <map>
#include <string>

#include "core/scene/dataset.h"
#include "core/util/result.h"

namespace ogsgg {

using ImageTags = std::map<std::string, std::map<std::string, std::string>>;  // image id -> tag -> value

Result<ImageTags> readGqaTags(const std::string& path);
/** Copies the tags onto the dataset's images with the same id; returns how many images got tags. */
size_t applyTags(Dataset& dataset, const ImageTags& tags);

}  // namespace ogsgg
