#pragma once
// A progress bar on stderr for long CLI runs (only when stderr is a terminal).

#include <cstdio>
#include <string>
#include <unistd.h>

#include "core/util/parallel.h"

namespace ogsgg::cli {

inline ProgressFn progressBar(const std::string& label) {
  if (!::isatty(2)) return {};
  return [label](size_t done, size_t total) {
    const int width = 30;
    const int filled = total ? static_cast<int>(width * done / total) : width;
    std::fprintf(stderr, "\r%-10s [%s%s] %3d%% (%zu/%zu)", label.c_str(), std::string(static_cast<size_t>(filled), '#').c_str(),
                 std::string(static_cast<size_t>(width - filled), ' ').c_str(), total ? static_cast<int>(100 * done / total) : 100, done, total);
    if (done == total) std::fputc('\n', stderr);
    return true;
  };
}

}  // namespace ogsgg::cli
