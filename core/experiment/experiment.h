#pragma once
// The paper's experiment end to end (OG-SGG §3.2, §4, Tables 2-3): from a source dataset (or the
// synthetic VG-like world), prepare the three training sets — unmodified (its scores adapted to the
// ontology's predicates through the predicate map), filtered, filtered + augmented — train each chosen
// network on each, evaluate on the robot test set with post levels none / constraints / axioms, and
// write the whole report to a folder; repeated over seeds with mean and spread.

#include <functional>
#include <string>
#include <vector>

#include "core/eval/evaluation.h"
#include "core/eval/post_processor.h"
#include "core/ontology/ontology.h"
#include "core/pipeline/predicate_map.h"
#include "core/scene/dataset.h"
#include "core/train/distributed.h"

namespace ogsgg {

struct ExperimentOptions {
  std::string sourcePath;      // a dataset; or, when empty:
  size_t synthImages = 0;      // images of the synthetic VG-like source (one world per seed)
  std::string synthProfile = "vg-like";  // or vg-like-clean
  std::string ontologyPath, predicateMapPath, mapName = "teresa", vectorsPath, outDir;
  std::string testPath;        // the robot test set; or, when empty:
  size_t testSynthImages = 0;  // this many teresa-like images, the same for every seed (rendered when VRD-RANS runs)
  unsigned testSeed = 1000;
  /** The axioms level of the main table: implied triplets counted towards K (honest); a second axioms row
   *  per model gives them free, as the paper's figures do. */
  ImpliedTriplets implied = ImpliedTriplets::Count;
  Semantics semantics = Semantics::Restrictions;  // augmentation and post-processing (paper: the paper's axioms only)
  int bootstrapResamples = 2000;  // paired bootstrap over test images, per contrast
  unsigned bootstrapSeed = 1;
  size_t imageSeeds = 0;       // VRD-RANS runs on the first this many seeds only (0: all): it trains ~10x slower
  std::vector<std::string> architectures{"simple-semantic", "simple-semantic-positional"};
  std::vector<unsigned> seeds{1};
  int epochs = 6, patience = 2, threads = 0;
  double learningRate = 1e-3;  // the paper's 1e-5 needs far more epochs than this CPU allows
  int qualitativeImages = 3;
  /** Data-parallel training (not owned; null: one process): every rank runs the whole experiment on the
   *  same data and trains its shard of each model (TrainOptions::group); only rank 0 writes files. */
  ProcessGroup* group = nullptr;
  Status check() const;
};

struct ExperimentResult {
  std::vector<EvaluationReport> reports;  // one per seed (a seed's report lacks the rows of models it did not train)
  double seconds = 0;
};

/** Runs everything and writes outDir/{results.md, results.csv, results.json, stats.md, qualitative.md, loss-*.png|csv, graphs/}. */
Result<ExperimentResult> runExperiment(const ExperimentOptions& options, const std::function<void(const std::string&)>& log = {});

}  // namespace ogsgg
