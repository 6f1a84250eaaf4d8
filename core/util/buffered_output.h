#pragma once
// BufferedOutput: output that grows with the data (a constraint tensor, a dataset) written in
// chunks as it is made, never held whole in memory. A file target is saved atomically: the bytes
// go to a temporary beside it, renamed over the target by finish(); an unfinished output leaves
// the target untouched. The standard output is written as it comes; so are a character device or a FIFO
// named as the file (core/util/atomic_file.h: writeTargetOf), and a symlink's target is what is replaced.

#include <memory>
#include <string>
#include <string_view>

#include "core/util/result.h"

namespace ogsgg {

class BufferedOutput {
 public:
  /** Opens a temporary beside `path`; fails naming the file if its folder cannot take one. */
  static Result<std::unique_ptr<BufferedOutput>> toFile(const std::string& path);
  static std::unique_ptr<BufferedOutput> toStdout();
  ~BufferedOutput();
  BufferedOutput(const BufferedOutput&) = delete;
  BufferedOutput& operator=(const BufferedOutput&) = delete;

  /** Buffered; the first write error is kept and reported by finish(), later writes are dropped. */
  void write(std::string_view bytes);
  void put(char c) {
    if (m_buffer.size() >= kChunk) flush();
    m_buffer.push_back(c);
  }
  /** Flushes; a file is synced and renamed over its target. Call once. */
  Status finish();
  /** The target's name, for messages ("(standard output)" for stdout). */
  const std::string& name() const { return m_name; }

 private:
  static constexpr size_t kChunk = 1 << 20;
  BufferedOutput(int fd, std::string name, std::string tempPath);
  void flush();
  void writeAll(std::string_view bytes);
  std::string m_target;   // what the temporary is renamed over (a symlink's target)
  bool m_ownsFd = false;  // a device or FIFO opened by toFile: closed by finish()

  int m_fd = -1;
  std::string m_name;
  std::string m_tempPath;  // empty for stdout
  std::string m_buffer;
  std::string m_error;
  bool m_finished = false;
};

}  // namespace ogsgg
