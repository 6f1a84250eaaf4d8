#include "tests/support/test_paths.h"

#include <cstdlib>
#include <filesystem>
#include <unistd.h>

namespace ogsgg::test {

namespace fs = std::filesystem;

std::string repoPath(const std::string& relative) { return (fs::path(OGSGG_SOURCE_DIR) / relative).string(); }

std::string referencePath(const std::string& name) {
  const char* env = std::getenv("OGSGG_REFERENCE_DIR");
  const fs::path dir = env ? fs::path(env) : fs::path(OGSGG_SOURCE_DIR).parent_path() / "shared" / "reference";
  const fs::path file = dir / name;
  return fs::exists(file) ? file.string() : std::string();
}

std::string scratchDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ogsgg-test-" + std::to_string(::getpid()) + "-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

}  // namespace ogsgg::test
