#pragma once
// `ogsgg evaluate`: argument glue over core/eval.

#include <CLI/CLI.hpp>

namespace ogsgg::cli {

void addEvaluateCommand(CLI::App& app, int& exitCode);

}  // namespace ogsgg::cli
