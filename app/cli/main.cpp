// ogsgg: the headless command line of OG-SGG Studio.

#include <iostream>

#include <CLI/CLI.hpp>

#include "app/cli/dataset_command.h"
#include "app/cli/evaluate_command.h"
#include "app/cli/model_commands.h"
#include "app/cli/ontology_command.h"
#include "app/cli/synth_command.h"
#include "app/cli/vectors_command.h"

int main(int argc, char** argv) {
  CLI::App app{"ogsgg: ontology-guided scene graph generation (OG-SGG) tools"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "ogsgg 0.1.0");
  int exitCode = 0;
  ogsgg::cli::addOntologyCommand(app, exitCode);
  ogsgg::cli::addDatasetCommand(app, exitCode);
  ogsgg::cli::addEvaluateCommand(app, exitCode);
  ogsgg::cli::addVectorsCommand(app, exitCode);
  ogsgg::cli::addSynthCommand(app, exitCode);
  ogsgg::cli::addPredictCommand(app, exitCode);
#ifdef OGSGG_WITH_TORCH
  ogsgg::cli::addTrainCommand(app, exitCode);
  ogsgg::cli::addExperimentCommand(app, exitCode);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : 1;
  }
  return exitCode;
}
