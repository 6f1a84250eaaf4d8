#pragma once
// core/train: LibTorch twins of the embedded networks and their trainer (DESIGN.md "Networks",
// OG-SGG §4.2-4.3): one minibatch per image of 32 pairs (16 with ground truth, then unannotated
// pairs, then random duplicates), the pairwise ranking loss, AdamW, early stopping with patience 2
// restoring the best weights; seeded. LibTorch stays inside this library's .cpp files.

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/model/safetensors.h"
#include "core/model/scene_graph_model.h"
#include "core/scene/dataset.h"
#include "core/train/distributed.h"

namespace ogsgg {

struct TrainOptions {
  ModelSpec spec;            // architecture and sizes; predicates are taken from the training set
  int epochs = 20;
  double learningRate = 1e-5;  // the paper's; short runs want more
  double weightDecay = 1e-5;
  int patience = 2;
  unsigned seed = 3135134162u;
  int threads = 0;           // 0: one for the small networks, every core for a 64×64 mask branch
  std::string lossCsv;       // when set: epoch, train loss, validation loss per line
  std::string lossPng;       // when set: the two curves as a plot
  std::string checkpointDir; // when set: the state after each epoch (weights, best weights, optimizer)
  bool resume = false;       // continue from checkpointDir's state
  std::string trainImages;   // VRD-RANS: folders of the images (<image id>.png, .jpg, …)
  std::string valImages;
  std::function<bool()> cancelled;  // polled between minibatches: true stops training ("training cancelled")
  /** Images whose gradients are averaged into one optimizer step (the minibatch is still one image's
   *  32 pairs): the same update as that many data-parallel ranks, each taking one of the images. */
  int gradAccum = 1;
  /** Data-parallel training: this rank's group (not owned; null: one process). Every rank gets the same
   *  shuffled order; step j's W x gradAccum images are dealt round-robin to the W ranks, their gradients
   *  summed by one all-reduce and divided by the step's image count; validation loss is summed over the
   *  ranks' shards, so early stopping decides the same everywhere. Only rank 0 writes the loss files and
   *  checkpoints (all ranks read them on resume). The weights are compared across ranks at the end. */
  ProcessGroup* group = nullptr;
  std::string device = "cpu";  // "cpu", or "cuda[:i]" with a CUDA build of LibTorch
  Status check() const;
};

struct EpochReport {
  int epoch = 0;
  double trainLoss = 0, valLoss = 0, imagesPerSecond = 0;  // images/s: this rank's images
  double allreduceSeconds = 0;  // this epoch's time in gradient all-reduces (distributed runs)
  size_t steps = 0;             // optimizer steps this epoch
  size_t allreduceFloats = 0;   // values in each step's all-reduce (gradients and batch-norm statistics)
};

/** Which pairs of an image go into its minibatch (DESIGN.md): indices into the image's n(n−1) pair rows. */
std::vector<int> sampleMinibatch(const SceneGraph& image, unsigned seed, int size = 32, int positives = 16);

/** The ranking loss of DESIGN.md on a [pairs × P] score block and its 0/1 targets, and its gradient. */
double rankingLoss(const std::vector<float>& scores, const std::vector<float>& targets, int pairs, int predicates,
                   std::vector<float>* gradient = nullptr);

/**
 * Trains on `train`, early-stopping on `val` (same vocabularies). `vectors` gives every class a vector.
 * Returns the best weights as safetensors (with the model header). `progress` gets each epoch.
 */
Result<SafeTensors> trainModel(const Dataset& train, const Dataset& val, const SemanticVectors& vectors, const TrainOptions& options,
                               const std::function<void(const EpochReport&)>& progress = {});

/** Random weights of an architecture (BatchNorm with random running statistics), for parity tests. */
SafeTensors randomWeights(const ModelSpec& spec, unsigned seed);
/** LibTorch's forward pass (eval mode) on the same inputs SceneGraphModel::predict takes; the network is built once. */
class TorchPredictor {
 public:
  explicit TorchPredictor(const SafeTensors& weights);
  ~TorchPredictor();
  ScoreTable predict(const std::vector<std::vector<float>>& vectors, const std::vector<Box>& boxes, int width, int height, int threads = 1,
                     const FeatureMap* features = nullptr) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> m_impl;
};

/** One-off TorchPredictor(weights).predict(...). */
ScoreTable torchPredict(const SafeTensors& weights, const std::vector<std::vector<float>>& vectors, const std::vector<Box>& boxes,
                        int width, int height, int threads = 1, const FeatureMap* features = nullptr);

}  // namespace ogsgg
