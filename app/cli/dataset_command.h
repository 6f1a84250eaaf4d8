#pragma once
// `ogsgg dataset ...`: argument glue over core/scene and core/pipeline.

#include <CLI/CLI.hpp>

namespace ogsgg::cli {

void addDatasetCommand(CLI::App& app, int& exitCode);

}  // namespace ogsgg::cli
