#pragma once
// A Darknet .cfg checked by us before OpenCV reads it: OpenCV's importer trusts the file, and a hostile one
// crashes it (groups=0 divides by zero, a [yolo] mask index past the anchors or a [route] index out of the
// network reads out of bounds). Every index, size and count the importer uses is checked to be in range,
// text where a number goes is an error (not 0), and there is one [net] section, first.

#include <string>
#include <string_view>

#include "core/util/result.h"

namespace ogsgg {

/** `file` names the .cfg in messages, each with its line: "tiny.cfg:12: [yolo] (layer 2) mask=3: ...". */
Status checkDarknetCfg(const std::string& file, std::string_view text);

}  // namespace ogsgg
