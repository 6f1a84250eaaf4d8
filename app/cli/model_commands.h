#pragma once
// `ogsgg train` (with LibTorch) and `ogsgg predict`: argument glue over core/train and core/model.

#include <CLI/CLI.hpp>

namespace ogsgg::cli {

void addPredictCommand(CLI::App& app, int& exitCode);
#ifdef OGSGG_WITH_TORCH
void addTrainCommand(CLI::App& app, int& exitCode);
void addExperimentCommand(CLI::App& app, int& exitCode);
#endif

/** The shipped vectors, beside the executable's source tree. */
std::string defaultVectorsPath();
/** Where a dataset's images are when --images is not given: `images/` beside the dataset file or folder. */
std::string defaultImagesDir(const std::string& dataset);

}  // namespace ogsgg::cli
