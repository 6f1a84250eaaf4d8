#pragma once
// The --semantics option of the commands that build C, post-process or reason: which axioms they use.

#include <string>

#include <CLI/CLI.hpp>

namespace ogsgg::cli {

inline CLI::Option* addSemanticsOption(CLI::App* cmd, std::string& value) {
  return cmd
      ->add_option("--semantics", value,
                   "restrictions (the default): domain, range and the characteristics as the paper, plus the class restrictions "
                   "(∀ and ≤ 0 clear cells of C, ≤ 1 is functional for the class's members) and property chains in the closure; "
                   "paper: the paper's axioms only")
      ->check(CLI::IsMember({"paper", "restrictions"}));
}

}  // namespace ogsgg::cli
