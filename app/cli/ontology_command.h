#pragma once
// `ogsgg ontology ...`: argument glue over core/ontology.

#include <CLI/CLI.hpp>

namespace ogsgg::cli {

/** Registers the subcommand; `exitCode` receives the result of whichever command ran. */
void addOntologyCommand(CLI::App& app, int& exitCode);

}  // namespace ogsgg::cli
