#include <iostream>
#include <memory>

#include "app/cli/model_commands.h"
#include "core/experiment/experiment.h"

namespace ogsgg::cli {

void addExperimentCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<ExperimentOptions>();
  o->vectorsPath = defaultVectorsPath();
  auto seeds = std::make_shared<std::vector<unsigned>>(std::vector<unsigned>{1});
  CLI::App* cmd = app.add_subcommand("experiment",
                                     "The paper's experiment end to end: prepare the three training sets, train, evaluate with every post level, "
                                     "write the report (Tables 2 and 3, CSV/JSON, loss curves, graphs, results.md)");
  cmd->add_option("--source", o->sourcePath, "source dataset (e.g. VG-SGG.h5 or og-sgg JSON)");
  cmd->add_option("--synth", o->synthImages, "instead of --source: this many images of the synthetic VG-like world (one per seed)");
  cmd->add_option("--ontology", o->ontologyPath, "ontology")->required();
  cmd->add_option("--predicate-map", o->predicateMapPath, "TOML with [<name>.predicate_map]")->required();
  cmd->add_option("--map-name", o->mapName, "table name in the map file (default teresa)");
  cmd->add_option("--test", o->testPath, "robot test set")->required();
  cmd->add_option("--vectors", o->vectorsPath, "word vectors (default: the shipped WordNet vectors)");
  cmd->add_option("--arch", o->architectures, "networks (default simple-semantic,simple-semantic-positional; vrd-rans needs images)")->delimiter(',');
  cmd->add_option("--seeds", *seeds, "seeds, e.g. 1,2,3: the whole run per seed, mean and spread reported")->delimiter(',');
  cmd->add_option("--epochs", o->epochs, "at most this many epochs per model (default 6)");
  cmd->add_option("--lr", o->learningRate, "AdamW learning rate (default 1e-3)");
  cmd->add_option("--threads", o->threads, "threads (default: automatic)");
  cmd->add_option("--out", o->outDir, "report folder")->required();
  cmd->callback([o, seeds, &exitCode] {
    o->seeds = *seeds;
    auto r = runExperiment(*o, [](const std::string& m) { std::cerr << m << "\n"; });
    if (!r) {
      std::cerr << "ogsgg: " << r.error().what() << "\n";
      exitCode = 1;
      return;
    }
    std::cerr << "wrote " << o->outDir << "/results.md (" << static_cast<int>(r->seconds) << " s)\n";
    exitCode = 0;
  });
}

}  // namespace ogsgg::cli
