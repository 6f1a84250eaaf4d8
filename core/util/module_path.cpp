#include "core/util/module_path.h"

#include <cstdlib>
#include <filesystem>

#include <dlfcn.h>

namespace ogsgg {

namespace {

namespace fs = std::filesystem;

// The running executable's folder ("" when /proc is not mounted).
fs::path executableDir() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  return ec ? fs::path() : exe.parent_path();
}

}  // namespace

std::string modulePath(const std::string& file) {
  std::error_code ec;
  auto in = [&](const fs::path& dir) -> std::string {
    if (dir.empty()) return {};
    const fs::path p = dir / file;
    return fs::is_regular_file(p, ec) ? p.lexically_normal().string() : std::string();
  };
  if (const char* env = std::getenv("OGSGG_MODULE_DIR"); env && *env)
    if (std::string p = in(env); !p.empty()) return p;
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&modulePath), &info) && info.dli_fname)
    if (std::string p = in(fs::path(info.dli_fname).parent_path()); !p.empty()) return p;
#ifdef OGSGG_INSTALL_MODULE_SUBDIR
  if (const fs::path exe = executableDir(); !exe.empty())
    if (std::string p = in(exe / ".." / OGSGG_INSTALL_MODULE_SUBDIR); !p.empty()) return p;
#endif
#ifdef OGSGG_BUILD_MODULE_DIR
  if (std::string p = in(OGSGG_BUILD_MODULE_DIR); !p.empty()) return p;
#endif
  return file;
}

std::string dataDir() {
  if (const char* env = std::getenv("OGSGG_DATA_DIR"); env && *env) return env;
  std::error_code ec;
#ifdef OGSGG_INSTALL_DATA_SUBDIR
  if (const fs::path exe = executableDir(); !exe.empty()) {
    const fs::path installed = (exe / ".." / OGSGG_INSTALL_DATA_SUBDIR).lexically_normal();
    if (fs::is_directory(installed / "resources", ec)) return installed.string();
  }
#endif
#ifdef OGSGG_SOURCE_DIR
  return OGSGG_SOURCE_DIR;
#else
  return ".";
#endif
}

std::string dataPath(const std::string& relative) { return dataDir() + "/" + relative; }

}  // namespace ogsgg
