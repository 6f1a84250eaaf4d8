#include "core/util/module_path.h"

#include <cstdlib>
#include <filesystem>
#include <memory>
#include <vector>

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

// The folders dlopen would search for a bare name from the executable (LD_LIBRARY_PATH, its RUNPATH,
// the system's), as glibc reports them.
std::vector<std::string> librarySearchPath() {
  std::vector<std::string> dirs;
  void* self = ::dlopen(nullptr, RTLD_LAZY | RTLD_NOLOAD);
  if (!self) return dirs;
  Dl_serinfo size{};
  if (::dlinfo(self, RTLD_DI_SERINFOSIZE, &size) == 0 && size.dls_size >= sizeof(Dl_serinfo)) {
    std::unique_ptr<void, decltype(&std::free)> buffer(std::malloc(size.dls_size), &std::free);
    auto* info = static_cast<Dl_serinfo*>(buffer.get());
    *info = size;  // (the buffer is never null: new throws rather than return null)
    if (::dlinfo(self, RTLD_DI_SERINFO, info) == 0)
      for (unsigned i = 0; i < info->dls_cnt; ++i) dirs.emplace_back(info->dls_serpath[i].dls_name);
  }
  ::dlclose(self);
  return dirs;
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
  // An installed consumer's run path (find_package(OgSgg) adds <libdir>/ogsgg), or the build tree's.
  for (const std::string& dir : librarySearchPath())
    if (std::string p = in(dir); !p.empty()) return p;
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
