#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli/command_error.h"
#include "app/cli/command_list.h"
#include "app/cli/command_module.h"
#include "app/cli/model_commands.h"
#include "core/scene/image_files.h"
#include "app/cli/progress_bar.h"
#include "core/model/model_scores.h"
#include "core/scene/formats/dataset_format.h"

namespace ogsgg::cli {

namespace {

struct Options {
  std::string model, test, names, vectors = defaultVectorsPath(), output, images;
  int threads = 0, maxObjects = kDefaultMaxObjects;
};

int run(const Options& o) {
  auto model = SceneGraphModel::load(o.model);
  if (!model) return fail(model.error());
  auto vectors = SemanticVectors::load(o.vectors);
  if (!vectors) return fail(vectors.error());
  DatasetReadOptions r;
  r.namesPath = o.names;
  r.split = DatasetSplit::Test;
  auto test = readDataset(o.test, r);
  if (!test) return fail(test.error());
  const auto start = std::chrono::steady_clock::now();
  auto scores = predictDataset(*model, *test, *vectors,
                               {{o.threads, progressBar("predict")}, o.images.empty() ? imagesDirBeside(o.test) : o.images, nullptr, o.maxObjects});
  if (!scores) return fail(scores.error());
  if (auto s = writeScores(*scores, o.output); !s) return fail(s.error());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "wrote " << o.output << ": " << scores->images.size() << " images, " << scores->predicates.size() << " predicates ("
            << model->spec().architecture << "), " << 1000 * secs / std::max<size_t>(1, scores->images.size()) << " ms per image\n";
  return 0;
}

}  // namespace

void addPredictCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("predict", commandSummary("predict"));
  cmd->add_option("--model", o->model, "weights (.safetensors)")->required();
  cmd->add_option("--test", o->test, "dataset with boxes (any readable format)")->required();
  cmd->add_option("--names", o->names, "names file of an og-sgg JSON dataset");
  cmd->add_option("--vectors", o->vectors, "word vectors for the class names (default: the shipped WordNet vectors)");
  cmd->add_option("--images", o->images, "VRD-RANS: folder of the images, <image id>.png or .jpg (default: images/ beside the dataset)");
  cmd->add_option("-o,--output", o->output, "scores: .zip of <image id>.npy, or .json")->required();
  cmd->add_option("--max-objects", o->maxObjects,
                  "an image with more boxes is an error (default 500: all n(n-1) pairs are scored; 0 = no limit)")
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--threads", o->threads, "worker threads (default: every core)");
  cmd->callback([o, &exitCode] { exitCode = run(*o); });
}

}  // namespace ogsgg::cli

OGSGG_COMMAND_MODULE(ogsgg::cli::addPredictCommand)
