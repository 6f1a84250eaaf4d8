#pragma once
// Writing and reading the small files that hostile-input tests make, shared by the CLI tests.

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "core/util/text.h"
#include "tests/support/test_paths.h"

namespace ogsgg::test {

/** Bounds on time (never on results) widen in a sanitized build, which runs several times slower. */
#if defined(__SANITIZE_ADDRESS__)  // gcc
#define OGSGG_TEST_SANITIZED 1
#elif defined(__has_feature)  // clang
#if __has_feature(address_sanitizer)
#define OGSGG_TEST_SANITIZED 1
#endif
#endif
#ifdef OGSGG_TEST_SANITIZED
inline constexpr double kTimeScale = 5.0;
#else
inline constexpr double kTimeScale = 1.0;
#endif

inline void writeBytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << "cannot write " << path;
}

inline std::string slurp(const std::string& path) {
  std::string text;
  EXPECT_TRUE(readFile(path, text)) << "cannot read " << path;
  return text;
}

/** Copies the sample dataset's names file beside `dataset` as <stem>-names.json (found by the readers). */
inline void copyNamesBeside(const std::string& dataset) {
  const std::filesystem::path p(dataset);
  writeBytes((p.parent_path() / (p.stem().string() + "-names.json")).string(),
             slurp(repoPath("sample_data/teresa-like/teresa-like-names.json")));
}

}  // namespace ogsgg::test
