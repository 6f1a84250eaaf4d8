#include "core/util/result.h"

namespace ogsgg {

std::string Error::what() const {
  std::string out;
  if (!file.empty()) {
    out = file;
    if (line > 0) out += ":" + std::to_string(line);
    if (!field.empty()) out += " (" + field + ")";
    out += ": ";
  } else if (!field.empty()) {
    out = field + ": ";
  }
  return out + message;
}

Error makeError(std::string message) {
  Error e;
  e.message = std::move(message);
  return e;
}

Error makeFileError(std::string file, std::string message, int line) {
  Error e;
  e.file = std::move(file);
  e.line = line;
  e.message = std::move(message);
  return e;
}

Error cancelledError(const std::string& work) {
  Error e = makeError(work + " cancelled");
  e.cancelled = true;
  return e;
}

}  // namespace ogsgg
