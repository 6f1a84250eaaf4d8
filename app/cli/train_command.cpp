#include <chrono>
#include <iostream>
#include <memory>
#include <sstream>

#include "app/cli/command_error.h"
#include "app/cli/command_list.h"
#include "app/cli/command_module.h"
#include "app/cli/distributed_flags.h"
#include "app/cli/model_commands.h"
#include "core/model/model_spec.h"
#include "core/scene/image_files.h"
#include "core/scene/formats/dataset_format.h"
#include "core/train/trainer.h"

namespace ogsgg::cli {
namespace {

struct Options {
  std::string arch = "simple-semantic", train, val, trainImages, valImages, backbone = "builtin", backboneModel, backboneWeights, backboneLayer, trainNames, valNames, vectors = defaultVectorsPath(), output, lossCsv, lossPng, checkpoint;
  int epochs = 20, patience = 2, threads = 0, hidden = 0, maskSize = 64, maskDense = 0, backboneChannels = 0, backboneInput = 416, semanticWidth = 512, stateSize = 512;
  std::vector<int> maskChannels{96, 128, 64};
  double lr = 1e-5, wd = 1e-5;
  unsigned seed = 3135134162u;
  bool half = false, resume = false;
  int gradAccum = 1;
  std::string device = "cpu";
  DistributedFlags dist;
};

int run(const Options& o) {
  DistributedOptions dist;
  auto group = joinGroup(o.dist, o.device, dist);
  if (!group) return fail(group.error());
  const bool writer = dist.rank == 0;
  const std::string who = rankPrefix(dist);
  if (dist.distributed())
    std::cerr << who << "joined the group at " << dist.masterAddr << ":" << dist.masterPort << " (" << dist.source << ", Gloo)\n";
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
  t.spec = ModelSpec::defaults(o.arch);
  if (o.hidden > 0) t.spec.hidden = o.hidden;
  t.spec.maskSize = o.maskSize;
  if (o.maskChannels.size() != 3) return fail(makeError("--mask-channels takes three widths, e.g. 96,128,64"));
  t.spec.maskChannels = {o.maskChannels[0], o.maskChannels[1], o.maskChannels[2]};
  if (o.maskDense > 0) t.spec.maskDense = o.maskDense;
  t.spec.semanticWidth = o.semanticWidth;
  t.spec.stateSize = o.stateSize;
  t.spec.backbone.kind = o.backbone;
  t.spec.backbone.model = o.backboneModel;
  t.spec.backbone.weights = o.backboneWeights;
  t.spec.backbone.layer = o.backboneLayer;
  t.spec.backbone.inputSize = o.backboneInput;
  if (o.backbone == "builtin") t.spec.backbone.channels = builtinBackbone()->channels();
  else if (o.backboneChannels > 0) t.spec.backbone.channels = o.backboneChannels;
  else return fail(makeError("--backbone opencv-dnn needs --backbone-channels (the tapped layer's channel count)"));
  t.trainImages = o.trainImages.empty() ? imagesDirBeside(o.train) : o.trainImages;
  t.valImages = o.valImages.empty() ? imagesDirBeside(o.val) : o.valImages;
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
  t.gradAccum = o.gradAccum;
  t.device = o.device;
  t.group = group->get();
  const auto start = std::chrono::steady_clock::now();
  auto weights = trainModel(*train, *val, *vectors, t, [&](const EpochReport& r) {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cerr << who << "epoch " << r.epoch << "/" << o.epochs << "  train loss " << r.trainLoss << "  val loss " << r.valLoss << "  "
              << static_cast<int>(r.imagesPerSecond) << " images/s";
    if (dist.distributed())
      std::cerr << "  all-reduce " << (r.steps ? 1e3 * r.allreduceSeconds / static_cast<double>(r.steps) : 0.0) << " ms/step ("
                << r.allreduceFloats << " floats)";
    std::cerr << "  ETA " << static_cast<int>(elapsed / r.epoch * (o.epochs - r.epoch)) << " s\n";
  });
  if (!weights) return fail(weights.error());
  if (dist.distributed()) std::cerr << who << "weights identical on all " << dist.worldSize << " ranks (compared element by element)\n";
  if (!writer) return 0;  // rank 0 writes
  if (auto s = weights->write(o.output, o.half); !s) return fail(s.error());
  std::cerr << who << "wrote " << o.output << " (the epoch with the best validation loss)\n";
  return 0;
}

}  // namespace

void addTrainCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("train", commandSummary("train"));
  cmd->add_option("--arch", o->arch, "simple-semantic, simple-semantic-positional or vrd-rans")
      ->check(CLI::IsMember(architectureNames()));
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
  cmd->add_option("--threads", o->threads, "LibTorch threads (default: 1 for the small networks, which train fastest so, every core for 64×64 masks)");
  cmd->add_option("--hidden", o->hidden, "width of the fused dense layer (default 800 / 1200)");
  cmd->add_option("--mask-size", o->maskSize, "mask side (default 64; 32 for a CPU-sized model)");
  cmd->add_option("--mask-channels", o->maskChannels, "mask conv widths (default 96,128,64)")->delimiter(',');
  cmd->add_option("--mask-dense", o->maskDense, "mask vector size (default 250; VRD-RANS 512)");
  cmd->add_option("--train-images", o->trainImages, "VRD-RANS: the training images (default: images/ beside --train)");
  cmd->add_option("--val-images", o->valImages, "VRD-RANS: the validation images (default: images/ beside --val)");
  cmd->add_option("--backbone", o->backbone, "VRD-RANS feature map: builtin (default) or opencv-dnn")->check(CLI::IsMember({"builtin", "opencv-dnn"}));
  cmd->add_option("--backbone-model", o->backboneModel, "opencv-dnn: network file (.cfg of Darknet, or .onnx)");
  cmd->add_option("--backbone-weights", o->backboneWeights, "opencv-dnn: Darknet .weights");
  cmd->add_option("--backbone-layer", o->backboneLayer, "opencv-dnn: name of the layer to tap");
  cmd->add_option("--backbone-channels", o->backboneChannels, "opencv-dnn: channels of that layer (e.g. 512)");
  cmd->add_option("--semantic-width", o->semanticWidth, "VRD-RANS: width of the semantic branch (default 512)");
  cmd->add_option("--state-size", o->stateSize, "VRD-RANS: GRU state and second iteration dense (default 512)");
  cmd->add_option("--backbone-input", o->backboneInput, "opencv-dnn: input side in pixels (default 416)");
  cmd->add_option("--loss-csv", o->lossCsv, "write epoch, train loss, validation loss here");
  cmd->add_option("--loss-png", o->lossPng, "plot the loss curves here");
  cmd->add_option("--checkpoint", o->checkpoint, "keep the state after each epoch in this folder (weights, best weights, optimizer)");
  cmd->add_flag("--resume", o->resume, "continue from --checkpoint");
  cmd->add_flag("--half", o->half, "store the weights as float16");
  cmd->add_option("--grad-accum", o->gradAccum, "average the gradients of this many images per optimizer step (= that many data-parallel ranks)");
  cmd->add_option("--device", o->device, "cpu (default) or cuda[:index] (needs a CUDA build of LibTorch; Debian's is CPU-only)");
  addDistributedFlags(cmd, o->dist);
  cmd->add_option("-o,--output", o->output, "weights (.safetensors)")->required();
  cmd->callback([o, &exitCode] { exitCode = run(*o); });
}

}  // namespace ogsgg::cli

// One module for both LibTorch commands (experiment_command.cpp holds the other).
OGSGG_COMMAND_MODULE(ogsgg::cli::addTrainCommand, ogsgg::cli::addExperimentCommand)
