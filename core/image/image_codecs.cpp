#include "core/image/image_codecs.h"

#include <mutex>

#include <dlfcn.h>

#include "core/image/image_codecs_module.h"
#include "core/util/module_path.h"

namespace ogsgg {
namespace {

struct Codecs {
  ImageReadFn read = nullptr;
  ImageEncodePngFn encodePng = nullptr;
  std::string error;  // why the module is unusable
};

const Codecs& codecs() {
  static Codecs c;
  static std::once_flag once;
  std::call_once(once, [] {
    void* handle = ::dlopen(modulePath(kImageCodecsModule).c_str(), RTLD_NOW | RTLD_LOCAL);
    if (!handle) {
      const char* why = ::dlerror();
      c.error = std::string("the image codec module ") + kImageCodecsModule + " cannot be loaded (" +
                (why ? why : "unknown reason") + "); it is built beside the libraries in the build tree's lib/";
      return;
    }
    c.read = reinterpret_cast<ImageReadFn>(::dlsym(handle, kImageReadSymbol));
    c.encodePng = reinterpret_cast<ImageEncodePngFn>(::dlsym(handle, kImageEncodePngSymbol));
    if (!c.read || !c.encodePng)
      c.error = std::string(kImageCodecsModule) + " lacks its entry points (a module from another build?)";
  });
  return c;
}

}  // namespace

bool imageCodecsLoaded() {
  // RTLD_NOLOAD: ask without loading it.
  void* handle = ::dlopen(modulePath(kImageCodecsModule).c_str(), RTLD_NOW | RTLD_NOLOAD);
  if (handle) ::dlclose(handle);
  return handle != nullptr;
}

Result<cv::Mat> readImageFile(const std::string& path) {
  const Codecs& c = codecs();
  if (!c.read) return makeFileError(path, "cannot be read: " + c.error);
  cv::Mat image;
  std::string error;
  if (!c.read(path.c_str(), &image, &error)) return makeFileError(path, error);
  return image;
}

Result<std::vector<unsigned char>> encodePng(const cv::Mat& image, int compression) {
  const Codecs& c = codecs();
  if (!c.encodePng) return makeError("cannot encode a PNG: " + c.error);
  std::vector<unsigned char> png;
  std::string error;
  if (!c.encodePng(&image, compression, &png, &error)) return makeError("cannot encode a PNG: " + error);
  return png;
}

}  // namespace ogsgg
