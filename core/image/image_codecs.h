#pragma once
// Image files in and out through OpenCV's imgcodecs, which is loaded on first use: on Debian it
// drags in GDAL and ~140 shared libraries (0.14 s and ~40 MiB at start-up, measured here), which
// no command that never touches an image should pay. The codecs live in a small module,
// libogsgg_imagecodecs.so, found through the executable's run path (the build tree's lib/).

#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "core/util/result.h"

namespace ogsgg {

/** An image file decoded to 8-bit BGR; errors name the file. Images of more than 100 megapixels are refused
 *  from their header, before anything is decoded. */
Result<cv::Mat> readImageFile(const std::string& path);
/** PNG bytes of an 8-bit image; compression 0 (fast) to 9 (small). */
Result<std::vector<unsigned char>> encodePng(const cv::Mat& image, int compression = 3);

}  // namespace ogsgg
