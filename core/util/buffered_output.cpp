#include "core/util/buffered_output.h"

#include "core/util/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace ogsgg {

Result<std::unique_ptr<BufferedOutput>> BufferedOutput::toFile(const std::string& path) {
  auto where = writeTargetOf(path);  // a symlink's target; a device or FIFO written in place
  if (!where) return where.error();
  if (where->direct) {
    auto fd = openDirectTarget(where->path, path);
    if (!fd) return fd.error();
    auto out = std::unique_ptr<BufferedOutput>(new BufferedOutput(*fd, path, ""));
    out->m_ownsFd = true;
    return out;
  }
  auto temp = temporaryBeside(where->path, path);
  if (!temp) return temp.error();
  auto out = std::unique_ptr<BufferedOutput>(new BufferedOutput(temp->fd, path, temp->path));
  out->m_target = where->path;
  return out;
}

std::unique_ptr<BufferedOutput> BufferedOutput::toStdout() {
  return std::unique_ptr<BufferedOutput>(new BufferedOutput(STDOUT_FILENO, "(standard output)", ""));
}

BufferedOutput::BufferedOutput(int fd, std::string name, std::string tempPath)
    : m_fd(fd), m_name(std::move(name)), m_tempPath(std::move(tempPath)) {
  m_buffer.reserve(kChunk + 4096);
}

BufferedOutput::~BufferedOutput() {
  if (m_finished) return;
  if (!m_tempPath.empty()) {
    ::close(m_fd);
    ::unlink(m_tempPath.c_str());
  } else {
    flush();
    if (m_ownsFd) ::close(m_fd);
  }
}

void BufferedOutput::write(std::string_view bytes) {
  if (m_buffer.size() + bytes.size() > kChunk) flush();
  if (bytes.size() >= kChunk)
    writeAll(bytes);  // big pieces go straight through
  else
    m_buffer.append(bytes);
}

void BufferedOutput::flush() {
  writeAll(m_buffer);
  m_buffer.clear();
}

void BufferedOutput::writeAll(std::string_view bytes) {
  size_t done = 0;
  while (m_error.empty() && done < bytes.size()) {
    const ssize_t n = ::write(m_fd, bytes.data() + done, bytes.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      m_error = std::string("cannot write: ") + std::strerror(errno);
      break;
    }
    done += static_cast<size_t>(n);
  }
}

Status BufferedOutput::finish() {
  flush();
  m_finished = true;
  if (m_tempPath.empty()) {
    if (m_ownsFd && ::close(m_fd) != 0 && m_error.empty()) m_error = std::string("cannot close: ") + std::strerror(errno);
    if (!m_error.empty()) return makeFileError(m_name, m_error);
    return okStatus();
  }
  if (m_error.empty() && ::fsync(m_fd) != 0) m_error = std::string("cannot flush: ") + std::strerror(errno);
  if (::close(m_fd) != 0 && m_error.empty()) m_error = std::string("cannot close: ") + std::strerror(errno);
  if (m_error.empty() && std::rename(m_tempPath.c_str(), m_target.c_str()) != 0)
    m_error = std::string("cannot replace the file: ") + std::strerror(errno);
  if (!m_error.empty()) {
    ::unlink(m_tempPath.c_str());
    return makeFileError(m_name, m_error);
  }
  return okStatus();
}

}  // namespace ogsgg
