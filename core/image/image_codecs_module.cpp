// libogsgg_imagecodecs.so: the only code that links OpenCV's imgcodecs (see image_codecs.h).

#include <filesystem>

#include <opencv2/imgcodecs.hpp>

#include "core/image/image_codecs_module.h"

extern "C" __attribute__((visibility("default"))) bool ogsgg_image_read(const char* path, cv::Mat* out, std::string* error) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    *error = "does not exist (an image)";
    return false;
  }
  try {
    *out = cv::imread(path, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    *error = std::string("cannot be read as an image: ") + e.what();
    return false;
  } catch (const std::exception& e) {
    *error = std::string("cannot be read as an image: ") + e.what();
    return false;
  }
  if (out->empty()) {
    *error = "cannot be read as an image (not PNG, JPEG, BMP or TIFF, or truncated)";
    return false;
  }
  return true;
}

extern "C" __attribute__((visibility("default"))) bool ogsgg_image_encode_png(const cv::Mat* image, int compression,
                                                                              std::vector<unsigned char>* out,
                                                                              std::string* error) {
  try {
    if (!cv::imencode(".png", *image, *out, {cv::IMWRITE_PNG_COMPRESSION, compression})) {
      *error = "OpenCV could not encode the image";
      return false;
    }
  } catch (const std::exception& e) {
    *error = e.what();
    return false;
  }
  return true;
}
