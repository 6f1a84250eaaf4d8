#pragma once
// xz (LZMA2) compression through liblzma, for .json.xz datasets and .npy.xz tensors.

#include <functional>
#include <memory>
#include <string>
#include <string_view>

#include "core/util/result.h"

namespace ogsgg {

/** Preset 0-9 as xz's -0..-9. The default, 2, compresses VG-sized JSON ~4.5x at tens of MB/s; 6 (xz's
 *  default) gains ~20% in size at a twentieth of the speed. Uses every core. */
Result<std::string> compressXz(std::string_view data, int preset = 2);
/** Decompresses a complete .xz stream; a truncated or corrupt stream is an error, and so is one that
 *  expands more than 200-fold (beyond 64 MiB): an xz bomb stops as it expands, before memory runs out. */
Result<std::string> decompressXz(std::string_view data);
bool hasXzMagic(std::string_view data);

/** Compresses as the data comes (for outputs too large to hold: a constraint tensor of 4 GB): write() feeds
 *  bytes, each compressed piece goes to the sink, finish() ends the stream. Same stream as compressXz. */
class XzWriter {
 public:
  using Sink = std::function<void(std::string_view)>;
  static Result<std::unique_ptr<XzWriter>> start(Sink sink, int preset = 2);
  ~XzWriter();
  XzWriter(const XzWriter&) = delete;
  XzWriter& operator=(const XzWriter&) = delete;
  /** An encoder error is kept and reported by finish(); later writes are dropped. */
  void write(std::string_view bytes);
  void put(char c) { write(std::string_view(&c, 1)); }
  Status finish();

 private:
  struct State;
  explicit XzWriter(std::unique_ptr<State> state);
  bool run(int action);
  std::unique_ptr<State> m_state;
};

}  // namespace ogsgg
