#pragma once
// Where tests find their inputs. Reference files are third-party and live outside the repository
// (../shared/reference); tests that need them skip with a message when they are absent.

#include <string>

#include <gtest/gtest.h>

namespace ogsgg::test {

/** Absolute path of a file in the repository, e.g. repoPath("ontologies/teresa.owl"). */
std::string repoPath(const std::string& relative);
/** Absolute path of a reference file, or "" if ../shared/reference does not hold it. */
std::string referencePath(const std::string& name);
/** A fresh, empty folder for one test's outputs. */
std::string scratchDir(const std::string& name);

}  // namespace ogsgg::test

/** Skips the current test unless the reference file exists; sets `var` to its path. */
#define OGSGG_REQUIRE_REFERENCE(var, name)                                                                \
  const std::string var = ::ogsgg::test::referencePath(name);                                             \
  if (var.empty()) GTEST_SKIP() << "../shared/reference/" << name << " is absent (not part of the repo)"
