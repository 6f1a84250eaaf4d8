#include "core/util/atomic_file.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace ogsgg {
namespace {

Status writeAllTo(int fd, std::string_view bytes, const std::string& named) {
  size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      return makeFileError(named, std::string("cannot write: ") + std::strerror(errno));
    }
    written += static_cast<size_t>(n);
  }
  return okStatus();
}

}  // namespace

Result<WriteTarget> writeTargetOf(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) return makeError("no file name to write");
  fs::path p(path);
  std::error_code ec;
  // A chain of symlinks to its end (dangling or not): the bytes go to the final target, the links stay.
  for (int hops = 0; fs::is_symlink(fs::symlink_status(p, ec)); ++hops) {
    if (hops == 40) return makeFileError(path, "is a loop of symbolic links");
    const fs::path to = fs::read_symlink(p, ec);
    if (ec) return makeFileError(path, "is a symbolic link that cannot be read: " + ec.message());
    p = to.is_absolute() ? to : p.parent_path() / to;
  }
  const fs::file_status st = fs::status(p, ec);
  switch (st.type()) {
    case fs::file_type::not_found:
    case fs::file_type::regular: return WriteTarget{p.string(), false};
    case fs::file_type::character:
    case fs::file_type::fifo: return WriteTarget{p.string(), true};
    case fs::file_type::directory: return makeFileError(path, "is a folder; give a file name to write");
    case fs::file_type::block: return makeFileError(path, "is a block device (a disk): refusing to write it");
    case fs::file_type::socket: return makeFileError(path, "is a socket, not a file");
    default: return makeFileError(path, ec ? "cannot be examined: " + ec.message() : std::string("is not a file that can be written"));
  }
}

Result<int> openDirectTarget(const std::string& path, const std::string& named) {
  // Non-blocking first: a FIFO that nobody reads fails with ENXIO instead of blocking the writer forever.
  const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENXIO) return makeFileError(named, "is a named pipe that nobody reads: nothing would take what is written");
    return makeFileError(named, std::string("cannot be opened for writing: ") + std::strerror(errno));
  }
  const int flags = ::fcntl(fd, F_GETFL);
  if (flags >= 0) ::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);
  return fd;
}

Result<Temporary> temporaryBeside(const std::string& target, const std::string& named) {
  namespace fs = std::filesystem;
  const fs::path t(target);
  const fs::path dir = t.has_parent_path() ? t.parent_path() : fs::path(".");
  std::string tmpl = (dir / ("." + t.filename().string() + ".XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) return makeFileError(named, std::string("cannot create a temporary file beside it: ") + std::strerror(errno));
  ::fchmod(fd, 0644);
  return Temporary{fd, tmpl};
}

Status writeFileAtomic(const std::string& path, std::string_view bytes) {
  namespace fs = std::filesystem;
  auto where = writeTargetOf(path);
  if (!where) return where.error();
  if (where->direct) {
    auto fd = openDirectTarget(where->path, path);
    if (!fd) return fd.error();
    Status st = writeAllTo(*fd, bytes, path);
    if (::close(*fd) != 0 && st) st = makeFileError(path, std::string("cannot close: ") + std::strerror(errno));
    return st;
  }
  auto temp = temporaryBeside(where->path, path);
  if (!temp) return temp.error();
  const int fd = temp->fd;
  const std::string& tmpl = temp->path;
  if (Status st = writeAllTo(fd, bytes, path); !st) {
    ::close(fd);
    ::unlink(tmpl.c_str());
    return st;
  }
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    ::unlink(tmpl.c_str());
    return makeFileError(path, std::string("cannot flush: ") + std::strerror(errno));
  }
  if (std::rename(tmpl.c_str(), where->path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    ::unlink(tmpl.c_str());
    return makeFileError(path, "cannot replace the file: " + reason);
  }
  return okStatus();
}

}  // namespace ogsgg
