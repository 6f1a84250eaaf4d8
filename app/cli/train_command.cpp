#include <chrono>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/cli/model_commands.h"
#include "core/scene/formats/dataset_format.h"
#include "core/train/trainer.h"

namespace ogsgg::cli {
namespace {

struct Options {
  std::string arch = "simple-semantic", train, val, trainNames, valNames, vectors = defaultVectorsPath(), output, lossCsv, lossPng, checkpoint;
  int epochs = 20, patience = 2, threads = 0, hidden = 0, maskSize = 64, maskDense = 250;
  std::vector<int> maskChannels{96, 128, 64};
  double lr = 1e-5, wd = 1e-5;
  unsigned seed = 3135134162u;
  bool half = false, resume = false;
};

int fail(const Error& e) {
  std::cerr << "ogsgg: " << e.what() << "\n";
  return 1;
}

int run(const Options& o) {
  auto vectors = SemanticVectors::load(o.vectors);
  if (!vectors) return fail(vectors.error());
  DatasetReadOptions tr, vr;
  tr.namesPath = o.trainNames;
  vr.namesPath = o.valNames;
  auto train = readDataset(o.train, tr);
  if (!train) return fail(train.error());
  auto val = readDataset(o.val, vr);
  if (!val) return fail(val.error());
  if (train->predicates.names() != val->predicates.names() || train->classes.names() != val->classes.names())
    return fail(makeError(o.val + ": the validation set's vocabularies differ from the training set's"));
  TrainOptions t;
  t.spec.architecture = o.arch;
  t.spec.hidden = o.hidden > 0 ? o.hidden : (o.arch == "simple-semantic" ? 800 : 1200);
  t.spec.maskSize = o.maskSize;
  if (o.maskChannels.size() != 3) return fail(makeError("--mask-channels takes three widths, e.g. 96,128,64"));
  t.spec.maskChannels = {o.maskChannels[0], o.maskChannels[1], o.maskChannels[2]};
  t.spec.maskDense = o.maskDense;
  t.spec.vectors = o.vectors;
  t.epochs = o.epochs;
  t.learningRate = o.lr;
  t.weightDecay = o.wd;
  t.patience = o.patience;
  t.seed = o.seed;
  t.threads = o.threads;
  t.lossCsv = o.lossCsv;
  t.lossPng = o.lossPng;
  t.checkpointDir = o.checkpoint;
  t.resume = o.resume;
  const auto start = std::chrono::steady_clock::now();
  auto weights = trainModel(*train, *val, *vectors, t, [&](const EpochReport& r) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << "epoch " << r.epoch << "/" << o.epochs << "  train loss " << r.trainLoss << "  val loss " << r.valLoss << "  "
              << static_cast<int>(r.imagesPerSecond) << " images/s  ETA " << static_cast<int>(elapsed / r.epoch * (o.epochs - r.epoch)) << " s\n";
  });
  if (!weights) return fail(weights.error());
  if (auto s = weights->write(o.output, o.half); !s) return fail(s.error());
  std::cerr << "wrote " << o.output << " (the epoch with the best validation loss)\n";
  return 0;
}

}  // namespace

void addTrainCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("train", "Train a scene graph network with LibTorch (OG-SGG §4.1-4.3)");
  cmd->add_option("--arch", o->arch, "simple-semantic or simple-semantic-positional")
      ->check(CLI::IsMember({"simple-semantic", "simple-semantic-positional"}));
  cmd->add_option("--train", o->train, "training set")->required();
  cmd->add_option("--val", o->val, "validation set (early stopping)")->required();
  cmd->add_option("--train-names", o->trainNames, "names file of the training set (default: beside it)");
  cmd->add_option("--val-names", o->valNames, "names file of the validation set (default: beside it)");
  cmd->add_option("--vectors", o->vectors, "word vectors (default: the shipped WordNet vectors)");
  cmd->add_option("--epochs", o->epochs, "at most this many epochs (default 20)");
  cmd->add_option("--lr", o->lr, "AdamW learning rate (default 1e-5, the paper's)");
  cmd->add_option("--wd", o->wd, "AdamW weight decay (default 1e-5)");
  cmd->add_option("--patience", o->patience, "early-stopping patience in epochs (default 2)");
  cmd->add_option("--seed", o->seed, "random seed");
  cmd->add_option("--threads", o->threads, "LibTorch threads (default: every core)");
  cmd->add_option("--hidden", o->hidden, "width of the fused dense layer (default 800 / 1200)");
  cmd->add_option("--mask-size", o->maskSize, "mask side (default 64; 32 for a CPU-sized model)");
  cmd->add_option("--mask-channels", o->maskChannels, "mask conv widths (default 96,128,64)")->delimiter(',');
  cmd->add_option("--mask-dense", o->maskDense, "mask vector size (default 250)");
  cmd->add_option("--loss-csv", o->lossCsv, "write epoch, train loss, validation loss here");
  cmd->add_option("--loss-png", o->lossPng, "plot the loss curves here");
  cmd->add_option("--checkpoint", o->checkpoint, "keep the state after each epoch in this folder (weights, best weights, optimizer)");
  cmd->add_flag("--resume", o->resume, "continue from --checkpoint");
  cmd->add_flag("--half", o->half, "store the weights as float16");
  cmd->add_option("-o,--output", o->output, "weights (.safetensors)")->required();
  cmd->callback([o, &exitCode] { exitCode = run(*o); });
}

}  // namespace ogsgg::cli
