#pragma once
// Shared by the libFuzzer targets: readers that take a path get the input through a file of their
// own in a per-process scratch folder (the inputs stay in memory otherwise).

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <string_view>
#include <unistd.h>

namespace ogsgg::fuzz {

inline std::string scratch() {
  static const std::string dir = [] {
    const auto d = std::filesystem::temp_directory_path() / ("ogsgg-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d.string();
  }();
  return dir;
}

/** Writes bytes to scratch()/name (replacing it) and returns the path. */
inline std::string fileWith(std::string_view bytes, const std::string& name) {
  const std::string path = scratch() + "/" + name;
  if (FILE* f = std::fopen(path.c_str(), "wb")) {
    std::fwrite(bytes.data(), 1, bytes.size(), f);
    std::fclose(f);
  }
  return path;
}

/** Splits an input into two parts at the first "\n----\n" (the second part empty when absent). */
inline std::pair<std::string_view, std::string_view> splitTwo(std::string_view in) {
  const size_t at = in.find("\n----\n");
  if (at == std::string_view::npos) return {in, {}};
  return {in.substr(0, at), in.substr(at + 6)};
}

}  // namespace ogsgg::fuzz
