#include "app/cli/vectors_command.h"

#include "app/cli/command_error.h"
#include "app/cli/command_list.h"
#include "app/cli/command_module.h"

#include <chrono>
#include <cmath>
#include <iostream>
#include <memory>

#include "core/model/semantic_vectors.h"
#include "core/model/wordnet_embedding.h"
#include "core/util/text.h"

namespace ogsgg::cli {
namespace {

struct Options {
  std::string wordnet = "/usr/share/wordnet";
  std::string words, vectors, output;
  std::vector<std::string> pairs;
  int dim = 250;
  unsigned long long seed = 20221;
};

Result<std::vector<std::string>> readNames(const std::string& path) {
  std::string text;
  if (!readTextFile(path, text)) return makeFileError(path, readProblem(path));
  return nameLines(text);
}

int runBuild(const Options& o) {
  const auto start = std::chrono::steady_clock::now();
  auto wn = WordNetEmbedding::load(o.wordnet);
  if (!wn) return fail(wn.error());
  auto names = readNames(o.words);
  if (!names) return fail(names.error());
  std::vector<WordNetEmbedding::Entry> entries;
  for (const std::string& line : *names) {
    const size_t eq = line.find('=');
    if (eq == std::string::npos) entries.push_back({line, ""});
    else entries.push_back({trim(line.substr(0, eq)), trim(line.substr(eq + 1))});
  }
  std::vector<std::string> unknown;
  WordNetEmbeddingOptions opts;
  opts.dim = o.dim;
  opts.seed = o.seed;
  const SemanticVectors v = wn->build(entries, opts, &unknown);
  if (auto s = v.write(o.output); !s) return fail(s.error());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "wrote " << o.output << ": " << v.size() << " vectors of " << v.dim() << " for " << names->size() << " names in " << secs << " s\n";
  for (const std::string& u : unknown) std::cerr << "  not in WordNet: " << u << "\n";
  return 0;
}

int runCheck(const Options& o) {
  auto v = SemanticVectors::load(o.vectors);
  if (!v) return fail(v.error());
  std::cout << o.vectors << ": " << v->size() << " vectors of " << v->dim() << "\n";
  if (!o.words.empty()) {
    auto names = readNames(o.words);
    if (!names) return fail(names.error());
    for (std::string& n : *names)
      if (n.find('=') != std::string::npos) n = trim(n.substr(0, n.find('=')));
    const auto missing = v->missing(*names);
    std::cout << names->size() - missing.size() << " of " << names->size() << " names covered\n";
    for (const std::string& m : missing) std::cout << "  missing: " << m << "\n";
  }
  for (const std::string& pair : o.pairs) {
    const size_t comma = pair.find(',');
    if (comma == std::string::npos) return fail(makeError("--similarity takes A,B"));
    const auto a = v->lookup(pair.substr(0, comma), true), b = v->lookup(pair.substr(comma + 1), true);
    double dot = 0;
    for (int k = 0; k < v->dim(); ++k) dot += static_cast<double>(a.vector[static_cast<size_t>(k)]) * b.vector[static_cast<size_t>(k)];
    std::cout << "cos(" << pair << ") = " << dot << "\n";
  }
  return 0;
}

int runSubset(const Options& o) {
  auto v = SemanticVectors::load(o.vectors);
  if (!v) return fail(v.error());
  auto names = readNames(o.words);
  if (!names) return fail(names.error());
  for (const std::string& m : v->missing(*names)) std::cerr << "ogsgg: not covered: " << m << "\n";
  if (auto s = v->writeSubset(*names, o.output); !s) return fail(s.error());
  return 0;
}

}  // namespace

void addVectorsCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("vectors", commandSummary("vectors"));
  cmd->require_subcommand(1);
  CLI::App* build = cmd->add_subcommand("build", "Build WordNet-graph vectors for a list of names (no download, no training)");
  build->add_option("--wordnet", o->wordnet, "WordNet database folder (Debian's wordnet-base)");
  build->add_option("--words", o->words, "names, one a line ('#' comments)")->required();
  build->add_option("--dim", o->dim, "dimensions (default 250, as the paper's Wiki-words-250)");
  build->add_option("--seed", o->seed, "seed of the random directions");
  build->add_option("-o,--output", o->output, "output .vec")->required();
  build->callback([o, &exitCode] { exitCode = runBuild(*o); });
  CLI::App* check = cmd->add_subcommand("check", "Load a vector file, report coverage of names and similarities");
  check->add_option("VECTORS", o->vectors, ".vec text or word2vec binary")->required();
  check->add_option("--words", o->words, "names to check, one a line");
  check->add_option("--similarity", o->pairs, "A,B: print cos(A, B) (repeatable)");
  check->callback([o, &exitCode] { exitCode = runCheck(*o); });
  CLI::App* subset = cmd->add_subcommand("subset", "Write the vectors a vocabulary needs, from a big embedding file");
  subset->add_option("VECTORS", o->vectors, ".vec text or word2vec binary")->required();
  subset->add_option("--words", o->words, "names, one a line")->required();
  subset->add_option("-o,--output", o->output, "output .vec")->required();
  subset->callback([o, &exitCode] { exitCode = runSubset(*o); });
}

}  // namespace ogsgg::cli

OGSGG_COMMAND_MODULE(ogsgg::cli::addVectorsCommand)
