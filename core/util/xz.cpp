#include "core/util/xz.h"

#include <lzma.h>

namespace ogsgg {
namespace {

Result<std::string> runStream(lzma_stream& strm, std::string_view data, const char* what) {
  std::string out;
  char buffer[1 << 16];
  strm.next_in = reinterpret_cast<const uint8_t*>(data.data());
  strm.avail_in = data.size();
  for (;;) {
    strm.next_out = reinterpret_cast<uint8_t*>(buffer);
    strm.avail_out = sizeof buffer;
    const lzma_ret ret = lzma_code(&strm, LZMA_FINISH);
    out.append(buffer, sizeof buffer - strm.avail_out);
    if (ret == LZMA_STREAM_END) break;
    if (ret != LZMA_OK) {
      lzma_end(&strm);
      return makeError(std::string(what) + " failed (liblzma code " + std::to_string(ret) + ")");
    }
    if (strm.avail_in == 0 && strm.avail_out != 0) {
      lzma_end(&strm);
      return makeError(std::string(what) + " failed: the xz stream is truncated");
    }
  }
  lzma_end(&strm);
  return out;
}

}  // namespace

Result<std::string> compressXz(std::string_view data, int preset) {
  lzma_stream strm = LZMA_STREAM_INIT;
  if (lzma_easy_encoder(&strm, static_cast<uint32_t>(preset), LZMA_CHECK_CRC64) != LZMA_OK)
    return makeError("cannot start the xz encoder");
  return runStream(strm, data, "xz compression");
}

Result<std::string> decompressXz(std::string_view data) {
  lzma_stream strm = LZMA_STREAM_INIT;
  if (lzma_stream_decoder(&strm, UINT64_MAX, 0) != LZMA_OK) return makeError("cannot start the xz decoder");
  return runStream(strm, data, "xz decompression");
}

bool hasXzMagic(std::string_view data) {
  static constexpr unsigned char magic[6] = {0xFD, '7', 'z', 'X', 'Z', 0x00};
  if (data.size() < 6) return false;
  for (int i = 0; i < 6; ++i)
    if (static_cast<unsigned char>(data[i]) != magic[i]) return false;
  return true;
}

}  // namespace ogsgg
