#include "core/util/xz.h"

#include <algorithm>

#include <lzma.h>

namespace ogsgg {
namespace {

constexpr int kMaxXzRatio = 200;

// maxOut: stop with an error once the output passes it (0: no limit).
Result<std::string> runStream(lzma_stream& strm, std::string_view data, const char* what, uint64_t maxOut = 0) {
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
    if (maxOut && out.size() > maxOut) {
      lzma_end(&strm);
      return makeError(std::string(what) + " stopped: the data expands more than " + std::to_string(kMaxXzRatio) +
                       "-fold (an xz bomb, not a dataset)");
    }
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
  std::string out;
  auto writer = XzWriter::start([&out](std::string_view piece) { out.append(piece); }, preset);
  if (!writer) return writer.error();
  (*writer)->write(data);
  if (auto s = (*writer)->finish(); !s) return s.error();
  return out;
}

Result<std::string> decompressXz(std::string_view data) {
  lzma_stream strm = LZMA_STREAM_INIT;
  // Multi-threaded where the stream has several blocks (as compressXz writes them); one thread otherwise.
  lzma_mt mt{};
  mt.threads = std::max(1u, std::min(lzma_cputhreads(), 16u));
  mt.memlimit_threading = uint64_t{1} << 32;
  mt.memlimit_stop = UINT64_MAX;
  if (lzma_stream_decoder_mt(&strm, &mt) != LZMA_OK) return makeError("cannot start the xz decoder");
  // Real datasets compress 4-20-fold; a stream that expands far more is refused as it expands.
  return runStream(strm, data, "xz decompression", std::max<uint64_t>(uint64_t{64} << 20, data.size() * uint64_t{kMaxXzRatio}));
}

struct XzWriter::State {
  lzma_stream strm = LZMA_STREAM_INIT;
  Sink sink;
  std::string error;
  bool finished = false;
};

Result<std::unique_ptr<XzWriter>> XzWriter::start(Sink sink, int preset) {
  auto state = std::make_unique<State>();
  state->sink = std::move(sink);
  lzma_mt mt{};
  mt.threads = std::max(1u, std::min(lzma_cputhreads(), 16u));
  mt.preset = static_cast<uint32_t>(preset);
  mt.check = LZMA_CHECK_CRC64;
  if (lzma_stream_encoder_mt(&state->strm, &mt) != LZMA_OK) return makeError("cannot start the xz encoder");
  return std::unique_ptr<XzWriter>(new XzWriter(std::move(state)));
}

XzWriter::XzWriter(std::unique_ptr<State> state) : m_state(std::move(state)) {}

XzWriter::~XzWriter() { lzma_end(&m_state->strm); }

bool XzWriter::run(int action) {
  State& st = *m_state;
  uint8_t buffer[1 << 16];
  for (;;) {
    st.strm.next_out = buffer;
    st.strm.avail_out = sizeof buffer;
    const lzma_ret ret = lzma_code(&st.strm, static_cast<lzma_action>(action));
    if (const size_t made = sizeof buffer - st.strm.avail_out) st.sink(std::string_view(reinterpret_cast<const char*>(buffer), made));
    if (ret == LZMA_STREAM_END) return true;
    if (ret != LZMA_OK) {
      st.error = "xz compression failed (liblzma code " + std::to_string(ret) + ")";
      return false;
    }
    if (action == LZMA_RUN && st.strm.avail_in == 0) return true;
  }
}

void XzWriter::write(std::string_view bytes) {
  State& st = *m_state;
  if (!st.error.empty() || st.finished || bytes.empty()) return;
  st.strm.next_in = reinterpret_cast<const uint8_t*>(bytes.data());
  st.strm.avail_in = bytes.size();
  run(LZMA_RUN);
}

Status XzWriter::finish() {
  State& st = *m_state;
  if (st.error.empty() && !st.finished) {
    st.strm.next_in = nullptr;
    st.strm.avail_in = 0;
    run(LZMA_FINISH);
  }
  st.finished = true;
  if (!st.error.empty()) return makeError(st.error);
  return okStatus();
}

bool hasXzMagic(std::string_view data) {
  static constexpr unsigned char magic[6] = {0xFD, '7', 'z', 'X', 'Z', 0x00};
  if (data.size() < 6) return false;
  for (int i = 0; i < 6; ++i)
    if (static_cast<unsigned char>(data[i]) != magic[i]) return false;
  return true;
}

}  // namespace ogsgg
