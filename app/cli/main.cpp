// ogsgg: the headless command line of OG-SGG Studio. This launcher links no library of its own
// beyond the C++ runtime: it loads the one module a command needs (app/cli/command_module.h),
// which keeps `ogsgg --version` at a few milliseconds and LibTorch out of every command but
// training.

#include <cstring>
#include <iostream>
#include <string>

#include <dlfcn.h>

#include "app/cli/command_list.h"
#include "core/util/module_path.h"

namespace {

using ogsgg::cli::Command;
using ogsgg::cli::kCommands;

void usage(std::ostream& out) {
  out << "ogsgg: ontology-guided scene graph generation (OG-SGG) tools\n"
         "Usage: ogsgg COMMAND [OPTIONS]   (ogsgg COMMAND --help for its options)\n\n"
         "Options:\n  -h,--help    Print this help message and exit\n  --version    Display program version information and "
         "exit\n\n"
         "Commands:\n";
  for (const Command& c : kCommands) out << "  " << c.name << std::string(12 - std::strlen(c.name), ' ') << c.summary << "\n";
}

int loadAndRun(const Command& c, int argc, char** argv) {
  const std::string file = std::string("libogsgg_cmd_") + c.module + ".so";
  void* handle = ::dlopen(ogsgg::modulePath(file).c_str(), RTLD_LAZY | RTLD_LOCAL);
  if (!handle) {
    const std::string why = ::dlerror();
    const bool training = std::strcmp(c.module, "train") == 0;
    if (training && why.find(file + ":") != std::string::npos && why.find("torch") == std::string::npos)
      std::cerr << "ogsgg: " << c.name << " needs the LibTorch training engine, and this build has none (" << file
                << " was not built: LibTorch was not found when ogsgg was built). Install it (apt-get install libtorch-dev "
                   "libopenblas0-pthread) and rebuild; every other command works without it.\n";
    else if (training && why.find("torch") != std::string::npos)
      std::cerr << "ogsgg: " << c.name << " needs LibTorch, which is not installed here (" << why
                << "): apt-get install libtorch-dev libopenblas0-pthread\n";
    else
      std::cerr << "ogsgg: cannot load the " << c.name << " command (" << why << ")\n";
    return 1;
  }
  using Main = int (*)(int, char**);
  auto run = reinterpret_cast<Main>(::dlsym(handle, "ogsgg_command_main"));
  if (!run) {
    std::cerr << "ogsgg: " << file << " is not an ogsgg command module (no ogsgg_command_main)\n";
    return 1;
  }
  return run(argc, argv);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "ogsgg: a command is required\n";
    usage(std::cerr);
    return 1;
  }
  const std::string first = argv[1];
  if (first == "--version") {
    std::cout << "ogsgg " OGSGG_VERSION "\n";
    return 0;
  }
  if (first == "-h" || first == "--help") {
    usage(std::cout);
    return 0;
  }
  for (const Command& c : kCommands)
    if (first == c.name) return loadAndRun(c, argc, argv);
  std::cerr << "ogsgg: unknown command \"" << first << "\"\n";
  usage(std::cerr);
  return 1;
}
