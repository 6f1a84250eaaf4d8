#include "core/image/image_codecs.h"

#include <cstdint>
#include <cstdlib>
#include <mutex>
#include <utility>

#include <dlfcn.h>

#include "core/image/image_codecs_module.h"
#include "core/util/module_path.h"
#include "core/util/text.h"

namespace ogsgg {
namespace {

struct Codecs {
  ImageReadFn read = nullptr;
  ImageEncodePngFn encodePng = nullptr;
  std::string error;  // why the module is unusable
};

// The largest image decoded, stated: 100 megapixels (300 MB as 8-bit BGR; a 12,000 × 8,000 panorama fits).
constexpr uint64_t kMaxPixels = 100'000'000;

// Width and height from the first bytes of a PNG (IHDR), JPEG (the first SOFn marker) or BMP; 0 × 0 when the
// format is another or the header is not where it should be (OpenCV's own limit, set below, then applies).
std::pair<uint64_t, uint64_t> headerSize(const std::string& head) {
  auto byte = [&](size_t i) { return static_cast<uint64_t>(static_cast<unsigned char>(head[i])); };
  auto be32 = [&](size_t i) { return byte(i) << 24 | byte(i + 1) << 16 | byte(i + 2) << 8 | byte(i + 3); };
  if (head.size() >= 24 && head.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0 && head.compare(12, 4, "IHDR") == 0) return {be32(16), be32(20)};
  if (head.size() >= 26 && head[0] == 'B' && head[1] == 'M') {
    auto le32 = [&](size_t i) { return byte(i) | byte(i + 1) << 8 | byte(i + 2) << 16 | byte(i + 3) << 24; };
    const int64_t w = static_cast<int32_t>(le32(18)), h = static_cast<int32_t>(le32(22));
    return {static_cast<uint64_t>(w < 0 ? -w : w), static_cast<uint64_t>(h < 0 ? -h : h)};
  }
  if (head.size() >= 4 && byte(0) == 0xFF && byte(1) == 0xD8) {
    for (size_t i = 2; i + 9 < head.size();) {
      if (byte(i) != 0xFF) return {0, 0};
      if (byte(i + 1) == 0xFF) {  // a fill byte before a marker
        ++i;
        continue;
      }
      const uint64_t marker = byte(i + 1), length = byte(i + 2) << 8 | byte(i + 3);
      if (marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC)
        return {byte(i + 7) << 8 | byte(i + 8), byte(i + 5) << 8 | byte(i + 6)};
      if (length < 2) return {0, 0};
      i += 2 + static_cast<size_t>(length);
    }
  }
  return {0, 0};
}

const Codecs& codecs() {
  static Codecs c;
  static std::once_flag once;
  std::call_once(once, [] {
    // OpenCV checks every format's header against this before it decodes (read once, as imgcodecs loads);
    // a user's own setting of it stays.
    ::setenv("OPENCV_IO_MAX_IMAGE_PIXELS", std::to_string(kMaxPixels).c_str(), 0);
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

Result<cv::Mat> readImageFile(const std::string& path) {
  // The header first: a 30,000 × 30,000 PNG of a few KB would decompress to 2.6 GB.
  if (const auto [w, h] = headerSize(readHead(path, 64 * 1024)); w && h && w * h > kMaxPixels)
    return makeFileError(path, "is " + std::to_string(w) + " × " + std::to_string(h) + " pixels; images of at most " + std::to_string(kMaxPixels / 1'000'000) +
                                   " megapixels are read");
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
