#pragma once
// `ogsgg train` (ogsgg-train, with LibTorch) and `ogsgg predict`: argument glue over core/train and
// core/model; the default paths they share are in model_paths.cpp.

#include <CLI/CLI.hpp>

namespace ogsgg::cli {

void addPredictCommand(CLI::App& app, int& exitCode);
// In ogsgg-train only (they link LibTorch).
void addTrainCommand(CLI::App& app, int& exitCode);
void addExperimentCommand(CLI::App& app, int& exitCode);

/** The shipped vectors, beside the executable's source tree. */
std::string defaultVectorsPath();

}  // namespace ogsgg::cli
