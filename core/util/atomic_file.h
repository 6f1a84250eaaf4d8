#pragma once
// Saves that never leave a half-written file: write to a temporary beside the target, flush, then rename
// over it (rename is atomic on POSIX file systems). Only a regular file (or a new one) is replaced so: a
// symlink's target gets the bytes (the link stays a link); a character device or a FIFO (/dev/null,
// /dev/stdout's terminal or pipe, a named pipe with a reader) is written directly, never replaced by a
// regular file; a folder, a socket, a block device or a FIFO nobody reads is a clear error. Every writer of
// the project (CLI, inspect, Python, the studio's saves) goes through writeTargetOf().

#include <string>
#include <string_view>

#include "core/util/result.h"

namespace ogsgg {

/** Where a save of a path goes. */
struct WriteTarget {
  std::string path;     // the file to replace or write: the path itself, or a symlink's (final) target
  bool direct = false;  // a character device or FIFO: written in place, no temporary
};
/** `path` resolved for writing, or why nothing can be written there (the error names `path`). */
Result<WriteTarget> writeTargetOf(const std::string& path);
/** Opens a direct target for writing; a FIFO without a reader is an error at once, never a wait. */
Result<int> openDirectTarget(const std::string& path, const std::string& named);

/** A new temporary file beside `target` (same folder, so a rename over the target is atomic), mode 0644: its
 *  descriptor and path; the error names `named`. */
struct Temporary {
  int fd = -1;
  std::string path;
};
Result<Temporary> temporaryBeside(const std::string& target, const std::string& named);

Status writeFileAtomic(const std::string& path, std::string_view bytes);

}  // namespace ogsgg
