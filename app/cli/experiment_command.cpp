#include <iostream>
#include <memory>

#include "app/cli/command_list.h"
#include "app/cli/distributed_flags.h"
#include "app/cli/model_commands.h"
#include "app/cli/semantics_option.h"
#include "core/experiment/experiment.h"

namespace ogsgg::cli {

void addExperimentCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<ExperimentOptions>();
  o->vectorsPath = defaultVectorsPath();
  auto seeds = std::make_shared<std::vector<unsigned>>(std::vector<unsigned>{1});
  CLI::App* cmd = app.add_subcommand("experiment", commandSummary("experiment"));
  cmd->footer("It prepares the three training sets, trains, evaluates with every post level and writes the report (Tables 2 and 3, "
              "CSV/JSON, loss curves, graphs, results.md).");
  cmd->add_option("--source", o->sourcePath, "source dataset (e.g. VG-SGG.h5 or og-sgg JSON)");
  cmd->add_option("--synth", o->synthImages, "instead of --source: this many images of the synthetic VG-like world (one per seed)");
  cmd->add_option("--synth-profile", o->synthProfile,
                  "the synthetic source: vg-like (shaped like VG-SGG; map resources/maps/vg-teresa.toml, the default) or vg-like-clean "
                  "(the earlier one; map resources/maps/synth-teresa.toml)")
      ->check(CLI::IsMember({"vg-like", "vg-like-clean"}));
  cmd->add_option("--ontology", o->ontologyPath, "ontology")->required();
  cmd->add_option("--predicate-map", o->predicateMapPath, "TOML with [<name>.predicate_map]")->required();
  cmd->add_option("--map-name", o->mapName, "table name in the map file (default teresa)");
  cmd->add_option("--test", o->testPath, "robot test set");
  cmd->add_option("--test-synth", o->testSynthImages, "instead of --test: this many teresa-like test images, the same for every seed");
  cmd->add_option("--test-seed", o->testSeed, "seed of the --test-synth images (default 1000)");
  auto implied = std::make_shared<std::string>("count");
  cmd->add_option("--implied", *implied,
                  "axioms level of the main rows: implied triplets count towards K (count, the default), or free, or none; "
                  "an 'axioms (implied free)' row is added beside each model's count row")
      ->check(CLI::IsMember({"free", "count", "none"}));
  auto semantics = std::make_shared<std::string>("restrictions");
  addSemanticsOption(cmd, *semantics);
  cmd->add_option("--bootstrap", o->bootstrapResamples, "paired bootstrap resamples of the test images per contrast (default 2000)");
  cmd->add_option("--bootstrap-seed", o->bootstrapSeed, "seed of the bootstrap (default 1)");
  cmd->add_option("--vrd-rans-seeds", o->imageSeeds, "train VRD-RANS on the first N seeds only (default: all; it trains ~10x slower)");
  cmd->add_option("--vectors", o->vectorsPath, "word vectors (default: the shipped WordNet vectors)");
  cmd->add_option("--arch", o->architectures, "networks (default simple-semantic,simple-semantic-positional; vrd-rans needs images)")->delimiter(',');
  cmd->add_option("--seeds", *seeds, "seeds, e.g. 1,2,3: the whole run per seed, mean and spread reported")->delimiter(',');
  cmd->add_option("--epochs", o->epochs, "at most this many epochs per model (default 6)");
  cmd->add_option("--lr", o->learningRate, "AdamW learning rate (default 1e-3)");
  cmd->add_option("--threads", o->threads, "threads (default: automatic)");
  cmd->add_option("--out", o->outDir, "report folder")->required();
  auto dist = std::make_shared<DistributedFlags>();
  addDistributedFlags(cmd, *dist);
  cmd->callback([o, seeds, dist, implied, semantics, &exitCode] {
    o->semantics = *semantics == "paper" ? Semantics::Paper : Semantics::Restrictions;
    o->seeds = *seeds;
    if (auto mode = parseImplied(*implied)) o->implied = *mode;  // CLI11 checked the name
    // Data-parallel: every rank prepares the same sets and trains its shard; rank 0 writes the report.
    DistributedOptions settings;
    auto group = joinGroup(*dist, "cpu", settings);
    if (!group) {
      std::cerr << "ogsgg: " << group.error().what() << "\n";
      exitCode = 1;
      return;
    }
    o->group = group->get();
    const std::string who = rankPrefix(settings);
    auto r = runExperiment(*o, [&](const std::string& m) { std::cerr << who << m << "\n"; });
    if (!r) {
      std::cerr << "ogsgg: " << r.error().what() << "\n";
      exitCode = 1;
      return;
    }
    if (settings.rank == 0) std::cerr << who << "wrote " << o->outDir << "/results.md (" << static_cast<int>(r->seconds) << " s)\n";
    exitCode = 0;
  });
}

}  // namespace ogsgg::cli
