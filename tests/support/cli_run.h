#pragma once
// Runs the `ogsgg` executable (OGSGG_CLI, set by CMake) as a user would, capturing stdout and stderr.

#include <array>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace ogsgg::test {

struct CliRun {
  int code = -1;
  std::string out;  // stdout and stderr together
};

inline CliRun ogsgg(const std::string& args) {
  CliRun r;
  FILE* pipe = popen((std::string(OGSGG_CLI) + " " + args + " 2>&1").c_str(), "r");
  if (!pipe) return r;
  std::array<char, 4096> buf{};
  size_t n;
  while ((n = fread(buf.data(), 1, buf.size(), pipe)) > 0) r.out.append(buf.data(), n);
  const int status = pclose(pipe);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

}  // namespace ogsgg::test
