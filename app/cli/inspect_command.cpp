// `ogsgg inspect`: what the studio's predict view shows for one image, as files — the baseline and
// OG-SGG graphs (SVG, DOT), the pruned triplets with their reasons, the image's metrics, the captions,
// and the OG-SGG graph as Turtle individuals. Everything is computed by core/inspect, as in the studio.

#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli/command_error.h"
#include "app/cli/command_list.h"
#include "app/cli/command_module.h"
#include "app/cli/model_commands.h"
#include "app/cli/semantics_option.h"
#include "core/pipeline/model_predictions.h"
#include "core/scores/sgb_predictions.h"
#include "core/inspect/image_comparison.h"
#include "core/inspect/loaded_model.h"
#include "core/scene/formats/dataset_format.h"
#include "core/scene/image_files.h"
#include "core/util/atomic_file.h"
#include "core/util/text.h"

namespace ogsgg::cli {
namespace {

namespace fs = std::filesystem;

struct Options {
  std::string ontology, test, names, model, scores, vectors = defaultVectorsPath(), images, image, post = "axioms", out;
  int K = 16, k = 1;
  std::string semantics = "restrictions";
  std::string predictions, predictionInfo, predicateMap, classMap, mapName = "teresa";
};

Result<ScoreTable> scoresOf(const Options& o, const Dataset& ds, const SceneGraph& g) {
  if (!o.model.empty()) {
    auto model = LoadedModel::load(o.model, o.vectors);
    if (!model) return model.error();
    std::string file;
    if ((*model)->backbone) {  // VRD-RANS looks at the image
      auto found = findImage(o.images.empty() ? imagesDirBeside(o.test) : o.images, g.id);
      if (!found) return found.error();
      file = *found;
    }
    return predictImage(**model, ds, g, file);
  }
  Dataset one;  // the image alone, for the same shape check `ogsgg evaluate` makes
  one.classes = ds.classes;
  one.predicates = ds.predicates;
  one.images = {g};
  auto set = readScoresFor(o.scores, one);
  if (!set) return set.error();
  auto it = set->images.find(g.id);
  if (it == set->images.end()) return makeFileError(o.scores, "has no scores for image " + printable(g.id, 80));
  return it->second;
}

int run(const Options& o) {
  if (o.model.empty() + o.scores.empty() + o.predictions.empty() != 2) return fail(makeError("give --model, --scores or --predictions (one of them)"));
  if (o.K < 1) return fail(makeError("--K must be at least 1"));
  // The graphs are laid out by Graphviz, whose time grows fast with the edges (--K 5000 on 200 objects ran past a
  // minute): a drawing of more triplets than this is no picture anyone reads; `ogsgg evaluate` reports any K.
  constexpr int kMostDrawn = 500;
  if (o.K > kMostDrawn)
    return fail(makeError("--K " + std::to_string(o.K) + ": at most " + std::to_string(kMostDrawn) +
                          " triplets are drawn (ogsgg evaluate --K reports the metrics of any K)"));
  auto level = parsePostLevel(o.post);
  if (!level) return fail(level.error());
  auto onto = Ontology::load(o.ontology);
  if (!onto) return fail(onto.error());
  DatasetReadOptions r;
  r.namesPath = o.names;
  r.split = DatasetSplit::Test;
  auto ds = readDataset(o.test, r);
  if (!ds) return fail(ds.error());
  const SceneGraph* g = nullptr;
  for (const SceneGraph& image : ds->images)
    if (image.id == o.image) g = &image;
  if (!g) return fail(makeFileError(o.test, "has no image with the id " + printable(o.image, 80)));
  const int P = ds->predicates.size();
  if (o.k < 1 || o.k > P) return fail(makeError("--k must be from 1 to the number of predicates (" + std::to_string(P) + ")"));
  // A model's own output (--predictions): the graphs are drawn on its boxes and classes, not the annotated ones.
  std::optional<PredictionsWithBoxes> predicted;
  Result<ScoreTable> scores = makeError("");
  if (!o.predictions.empty()) {
    std::vector<std::string> notes;
    auto read = readModelPredictions({o.predictions, o.predictionInfo, o.predicateMap, o.classMap, o.mapName}, *onto, ds->predicates, &notes);
    if (!read) return fail(read.error());
    for (const std::string& n : notes) std::cerr << "ogsgg: note: " << n << "\n";
    predicted.emplace(std::move(read).value());
    g = nullptr;
    for (const SceneGraph& image : predicted->detections.images)
      if (image.id == o.image) g = &image;
    auto table = g ? predicted->scores.images.find(g->id) : predicted->scores.images.end();
    if (table == predicted->scores.images.end())
      return fail(makeFileError(o.predictions, "has no image " + printable(o.image, 80) + " with two or more boxes"));
    scores = table->second;
  } else {
    scores = scoresOf(o, *ds, *g);
  }
  if (!scores) return fail(scores.error());
  const Dataset& shown = predicted ? predicted->detections : *ds;

  const ImageComparison c =
      compareImage(*onto, shown, *g, *scores, o.K, o.k, *level, o.semantics == "paper" ? Semantics::Paper : Semantics::Restrictions);  // CLI11 checked it
  const auto [baseline, ogsgg] = layoutComparison(shown, *g, c);
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) return fail(makeFileError(o.out, "cannot create the folder: " + ec.message()));
  const std::pair<const char*, std::string> files[] = {
      {"baseline.svg", baseline.svg},
      {"baseline.dot", baseline.dot},
      {"ogsgg.svg", ogsgg.svg},
      {"ogsgg.dot", ogsgg.dot},
      {"pruned.md", prunedMarkdown(shown, *g, c, *level)},
      {"metrics.md", predicted ? std::string("The graphs are drawn on the model's own boxes: their recall against the annotation is SGDet's, "
                                             "`ogsgg evaluate --predictions`.\n")
                               : metricsMarkdown(c, o.K)},
      {"captions.txt", captions(shown, *g, c.ogsgg) + "\n"},
      {"ogsgg.ttl", sceneTurtle(*onto, shown, *g, c.ogsgg)},
  };
  for (const auto& [name, text] : files)
    if (auto s = writeFileAtomic((fs::path(o.out) / name).string(), text); !s) return fail(s.error());
  std::cerr << "wrote " << o.out << ": image " << printable(g->id, 80) << ", " << c.baseline.size() << " baseline and " << c.ogsgg.size()
            << " OG-SGG triplets, " << c.pruned.size() << " pruned (" << postLevelName(*level) << ", top " << o.K << ", k = " << o.k << ")\n";
  return 0;
}

void addInspectCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("inspect", commandSummary("inspect"));
  cmd->add_option("--ontology", o->ontology, "the ontology (OWL: RDF/XML, Turtle, N-Triples)")->required();
  cmd->add_option("--test", o->test, "the annotated dataset (any readable format)")->required();
  cmd->add_option("--names", o->names, "names file of an og-sgg JSON dataset");
  cmd->add_option("--model", o->model, "weights (.safetensors): run the model on the image's boxes");
  cmd->add_option("--scores", o->scores, "or a score file (.zip of <image id>.npy, or .json)");
  cmd->add_option("--predictions", o->predictions, "or a model's own output: Scene-Graph-Benchmark's custom_prediction.json (its boxes are drawn)");
  cmd->add_option("--prediction-info", o->predictionInfo, "its custom_data_info.json (default: beside it)");
  cmd->add_option("--predicate-map", o->predicateMap, "--predictions: TOML with [<name>.predicate_map] where the model's predicates are not the test set's");
  cmd->add_option("--class-map", o->classMap, "--predictions: TOML with [<name>.class_map] (ontology class = [the model's classes])");
  cmd->add_option("--map-name", o->mapName, "which [<name>...] table of the maps (default: teresa)");
  cmd->add_option("--vectors", o->vectors, "word vectors for the class names (default: the shipped WordNet vectors)");
  cmd->add_option("--images", o->images, "VRD-RANS: folder of the images (default: images/ beside the dataset)");
  cmd->add_option("--image", o->image, "the image's id")->required();
  cmd->add_option("--K", o->K, "triplets shown (top K, at most 500; default 16, as the studio)");
  cmd->add_option("--k", o->k, "graph constraint: predicates per pair (default 1)");
  cmd->add_option("--post", o->post, "post-processing level: none, constraints, axioms (default)");
  addSemanticsOption(cmd, o->semantics);
  cmd->add_option("-o,--output", o->out, "folder for the files")->required();
  cmd->callback([o, &exitCode] { exitCode = run(*o); });
}

}  // namespace
}  // namespace ogsgg::cli

OGSGG_COMMAND_MODULE(ogsgg::cli::addInspectCommand)
