#pragma once
// `ogsgg synth`: generate synthetic datasets (and images) of a profile.

#include <CLI/CLI.hpp>

namespace ogsgg::cli {

void addSynthCommand(CLI::App& app, int& exitCode);

}  // namespace ogsgg::cli
