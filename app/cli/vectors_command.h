#pragma once
// `ogsgg vectors ...`: build the default WordNet vectors, check coverage, write subsets.

#include <CLI/CLI.hpp>

namespace ogsgg::cli {

void addVectorsCommand(CLI::App& app, int& exitCode);

}  // namespace ogsgg::cli
