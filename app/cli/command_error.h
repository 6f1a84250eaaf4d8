#pragma once
// How a command reports a failure: "ogsgg: <file>:<line>: <sentence>" on stderr, exit status 1.

#include <iostream>

#include "core/util/result.h"

namespace ogsgg::cli {

inline int fail(const Error& e) {
  std::cerr << "ogsgg: " << e.what() << "\n";
  return 1;
}

}  // namespace ogsgg::cli
