#pragma once
// Each `ogsgg` command group is a module (libogsgg_cmd_<group>.so) that the launcher
// (app/cli/main.cpp) loads for that command alone, so a command loads only the libraries it
// uses: `ontology` never maps HDF5 or OpenCV, and only `train` and `experiment` map LibTorch.
// A module ends with OGSGG_COMMAND_MODULE(add...), naming the functions that declare its commands.

#include <initializer_list>

#include <CLI/CLI.hpp>

namespace ogsgg::cli {

using AddCommand = void (*)(CLI::App& app, int& exitCode);

/** Parses argv as `ogsgg` with the given commands and runs the one named; returns the exit code. */
inline int runCommands(int argc, char** argv, std::initializer_list<AddCommand> commands) {
  CLI::App app{"ogsgg: ontology-guided scene graph generation (OG-SGG) tools", "ogsgg"};
  app.require_subcommand(1);
  int exitCode = 0;
  for (AddCommand add : commands) add(app, exitCode);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 1;
  }
  return exitCode;
}

}  // namespace ogsgg::cli

/** The launcher calls this symbol; argv is the whole command line (argv[1] is the command). */
#define OGSGG_COMMAND_MODULE(...)                                                                   \
  extern "C" __attribute__((visibility("default"))) int ogsgg_command_main(int argc, char** argv) { \
    return ::ogsgg::cli::runCommands(argc, argv, {__VA_ARGS__});                                    \
  }
