#pragma once
// The entry points of libogsgg_imagecodecs.so, shared by the module and its loader
// (image_codecs.cpp). Both sides are built together, so C++ types may cross; exceptions may not.

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace ogsgg {

inline constexpr const char* kImageCodecsModule = "libogsgg_imagecodecs.so";
inline constexpr const char* kImageReadSymbol = "ogsgg_image_read";
inline constexpr const char* kImageEncodePngSymbol = "ogsgg_image_encode_png";

/** false with a sentence in *error when the file is not an image OpenCV decodes. */
using ImageReadFn = bool (*)(const char* path, cv::Mat* out, std::string* error);
using ImageEncodePngFn = bool (*)(const cv::Mat* image, int compression, std::vector<unsigned char>* out, std::string* error);

}  // namespace ogsgg
