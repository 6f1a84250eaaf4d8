#include "core/util/module_path.h"

#include <cstdlib>
#include <filesystem>

#include <dlfcn.h>

namespace ogsgg {

std::string modulePath(const std::string& file) {
  namespace fs = std::filesystem;
  std::error_code ec;
  auto in = [&](const fs::path& dir) -> std::string {
    const fs::path p = dir / file;
    return fs::is_regular_file(p, ec) ? p.string() : std::string();
  };
  if (const char* env = std::getenv("OGSGG_MODULE_DIR"); env && *env)
    if (std::string p = in(env); !p.empty()) return p;
  Dl_info info{};
  if (::dladdr(reinterpret_cast<void*>(&modulePath), &info) && info.dli_fname)
    if (std::string p = in(fs::path(info.dli_fname).parent_path()); !p.empty()) return p;
#ifdef OGSGG_BUILD_MODULE_DIR
  if (std::string p = in(OGSGG_BUILD_MODULE_DIR); !p.empty()) return p;
#endif
  return file;
}

}  // namespace ogsgg
