#include "core/experiment/experiment.h"

#include <algorithm>
#include <chrono>
#include <filesystem>

#include "core/eval/post_processor.h"
#include "core/experiment/experiment_report.h"
#include "core/inspect/image_comparison.h"
#include "core/model/model_scores.h"
#include "core/model/model_spec.h"
#include "core/ontology/scene_binding.h"
#include "core/pipeline/prepare.h"
#include "core/scene/formats/dataset_format.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/scene/image_files.h"
#include "core/synth/renderer.h"
#include "core/synth/scene_generator.h"
#include "core/train/trainer.h"
#include "core/util/atomic_file.h"
#include "core/util/text.h"

namespace ogsgg {
namespace {

namespace fs = std::filesystem;

struct Variant {
  std::string name;
  const Dataset* train;
  const Dataset* val;
  bool adapt;  // scores over source predicates, adapted through the predicate map
};

ModelSpec specFor(const std::string& arch) {
  ModelSpec s = ModelSpec::defaults(arch);
  if (arch != "simple-semantic") {  // the CPU-sized mask branch (the full one would not fit the time here)
    s.maskSize = 32;
    s.maskChannels = {32, 64, 32};
    s.maskDense = arch == "vrd-rans" ? 512 : 128;
    if (arch == "simple-semantic-positional") s.hidden = 512;
  }
  return s;
}

// zR@K's "seen in training" for the unmodified set: its triplets with each source predicate turned into the ontology
// predicates the map gives it (as its scores are adapted); by source names, nearly every test triplet would look unseen.
TrainingTriplets mappedTrainingTriplets(const Dataset& train, const PredicateMap& map) {
  TrainingTriplets out;
  for (const SceneGraph& g : train.images)
    for (const Triplet& t : g.triplets)
      for (int target : map.targetsOf[static_cast<size_t>(t.p)])
        out.add(train.classes.name(g.objects[static_cast<size_t>(t.s)].cls), map.targets.name(target), train.classes.name(g.objects[static_cast<size_t>(t.o)].cls));
  return out;
}

// Draws images 0..n-1 of a synthetic world to dir/<id>.png (rank 0 draws, the others wait for it).
Status renderScenes(const synth::SceneGenerator& gen, size_t n, const std::string& dir, bool writer, const ExperimentOptions& o) {
  if (writer)
    if (auto s = synth::writePngs(gen, n, dir, {o.threads, {}}); !s) return s;
  if (o.group) return o.group->barrier();
  return okStatus();
}

}  // namespace

Status ExperimentOptions::check() const {
  if (sourcePath.empty() == (synthImages == 0)) return makeError("give a source dataset or a number of synthetic images (one of them)");
  if (testPath.empty() == (testSynthImages == 0)) return makeError("give a test set or a number of synthetic test images (one of them)");
  if (ontologyPath.empty() || predicateMapPath.empty() || outDir.empty())
    return makeError("the ontology, the predicate map and the output folder are all needed");
  if (auto p = synth::parseProfile(synthProfile); !p || *p == synth::Profile::TeresaLike)
    return makeError("unknown source profile " + synthProfile + " (vg-like, vg-like-clean)");
  if (bootstrapResamples < 1) return makeError("the bootstrap needs at least one resample");
  if (architectures.empty() || seeds.empty()) return makeError("at least one architecture and one seed");
  for (const std::string& a : architectures)
    if (const std::string problem = architectureProblem(a); !problem.empty()) return makeError(problem);
  return okStatus();
}

Result<ExperimentResult> runExperiment(const ExperimentOptions& o, const std::function<void(const std::string&)>& log) {
  if (auto s = o.check(); !s) return s.error();
  const auto start = std::chrono::steady_clock::now();
  auto say = [&](const std::string& m) {
    if (log) log(m);
  };
  const bool writer = !o.group || o.group->rank() == 0;  // a distributed run's files are rank 0's
  std::error_code ec;
  if (writer) fs::create_directories(fs::path(o.outDir) / "graphs", ec);
  if (ec) return makeFileError(o.outDir, "cannot be created: " + ec.message());
  auto onto = Ontology::load(o.ontologyPath);
  if (!onto) return onto.error();
  auto vectors = SemanticVectors::load(o.vectorsPath);
  if (!vectors) return vectors.error();
  const bool images = std::find(o.architectures.begin(), o.architectures.end(), "vrd-rans") != o.architectures.end();
  const synth::Profile sourceProfile = *synth::parseProfile(o.synthProfile);
  // The robot test set: a file, or teresa-like images made for this run (the same for every seed: the seeds' rows pair up).
  Result<Dataset> test = makeError("no test set");
  std::string testImages, testName = o.testPath;
  if (o.testSynthImages > 0) {
    const synth::SceneGenerator gen(synth::Profile::TeresaLike, o.testSeed);
    test = gen.dataset(o.testSynthImages, {o.threads, {}});
    const fs::path dir = fs::path(o.outDir) / "test";
    testName = "teresa-like, " + std::to_string(o.testSynthImages) + " images of seed " + std::to_string(o.testSeed) + " (test/teresa-like.json)";
    if (writer) {
      fs::create_directories(dir, ec);
      if (auto s = writeOgsggJson(*test, (dir / "teresa-like.json").string(), (dir / "teresa-like-names.json").string()); !s) return s.error();
    }
    if (images) {
      testImages = (dir / "images").string();
      say("rendering the " + std::to_string(o.testSynthImages) + " test images");
      if (auto s = renderScenes(gen, o.testSynthImages, testImages, writer, o); !s) return s.error();
    }
  } else {
    DatasetReadOptions testRead;
    testRead.split = DatasetSplit::Test;
    test = readDataset(o.testPath, testRead);
    testImages = imagesDirBeside(o.testPath);
  }
  if (!test) return test.error();
  auto table = readNameMap(o.predicateMapPath, o.mapName, "predicate_map");
  if (!table) return table.error();
  const SceneBinding testBinding = SceneBinding::bind(*onto, test->classes, test->predicates);

  ExperimentResult result;
  std::string statsText, qualitative;
  for (size_t si = 0; si < o.seeds.size(); ++si) {
    const unsigned seed = o.seeds[si];
    const bool imagesThisSeed = images && (o.imageSeeds == 0 || si < o.imageSeeds);
    const synth::SceneGenerator world(sourceProfile, seed);
    Result<Dataset> source = o.sourcePath.empty() ? Result<Dataset>(world.dataset(o.synthImages, {o.threads, {}})) : readDataset(o.sourcePath);
    if (!source) return source.error();
    std::string sourceImages = o.sourcePath.empty() ? "" : imagesDirBeside(o.sourcePath);  // every split keeps the source's image ids
    if (imagesThisSeed && o.sourcePath.empty()) {
      sourceImages = (fs::path(o.outDir) / ("source-seed" + std::to_string(seed)) / "images").string();
      say("seed " + std::to_string(seed) + ": rendering the " + std::to_string(o.synthImages) + " source images");
      if (auto s = renderScenes(world, o.synthImages, sourceImages, writer, o); !s) return s.error();
    }
    auto map = PredicateMap::bind(*table, *onto, source->predicates);
    if (!map) return map.error();
    const ClassBinding classes = ClassBinding::byLabel(*onto, source->classes);
    PrepareOptions p;
    p.seed = seed;
    p.semantics = o.semantics;
    p.run = {o.threads, {}};
    const PrepareResult augmented = prepareDataset(*source, *onto, *map, &classes, p);
    p.augment = false;
    const PrepareResult filtered = prepareDataset(*source, *onto, *map, &classes, p);
    const StratifiedSplit unmodified = stratifiedSplit(*source, p.validationRatio, seed);
    if (si == 0)
      statsText = statsTable({{"Base", augmented.base}, {"Filter", augmented.afterFilter}, {"F.+Aug.", augmented.afterAugment},
                              {"train (F.+Aug.)", augmented.train}, {"val (F.+Aug.)", augmented.validation}, {"test", computeStats(*test)}});
    const std::vector<Variant> variants{{"unmodified", &unmodified.first, &unmodified.second, true},
                                        {"filtered", &filtered.split.first, &filtered.split.second, false},
                                        {"filtered+augmented", &augmented.split.first, &augmented.split.second, false}};
    EvaluationReport report;
    EvaluationOptions eval;
    eval.ks = {1, test->predicates.size()};
    eval.implied = o.implied;
    eval.semantics = o.semantics;
    EvaluationOptions freeImplied = eval;  // the paper's figures' way, beside it
    freeImplied.levels = {PostLevel::Axioms};
    freeImplied.implied = ImpliedTriplets::Free;
    for (const std::string& arch : o.architectures)
      for (const Variant& v : variants) {
        if (arch == "vrd-rans" && !imagesThisSeed) continue;
        const std::string tag = arch + "-" + v.name + "-seed" + std::to_string(seed);
        say("seed " + std::to_string(seed) + ": training " + arch + " on the " + v.name + " set (" + std::to_string(v.train->images.size()) + " images)");
        TrainOptions t;
        t.spec = specFor(arch);
        t.spec.vectors = o.vectorsPath;
        t.epochs = o.epochs;
        t.patience = o.patience;
        t.learningRate = o.learningRate;
        t.seed = seed;
        t.threads = o.threads;
        t.group = o.group;
        t.lossCsv = (fs::path(o.outDir) / ("loss-" + tag + ".csv")).string();
        t.lossPng = (fs::path(o.outDir) / ("loss-" + tag + ".png")).string();
        if (arch == "vrd-rans") t.trainImages = t.valImages = sourceImages;
        auto weights = trainModel(*v.train, *v.val, *vectors, t);
        if (!weights) return weights.error();
        auto model = SceneGraphModel::fromTensors(*weights, tag);
        if (!model) return model.error();
        auto scores = predictDataset(*model, *test, *vectors, {{o.threads, {}}, arch == "vrd-rans" ? testImages : "", nullptr});
        if (!scores) return scores.error();
        if (v.adapt) {
          if (auto s = adaptScores(*scores, map->sourcesOf(test->predicates), map->targetsOf.size(), test->predicates.names(), tag); !s) return s.error();
        } else if (auto s = alignScores(*scores, test->predicates.names(), tag, MissingColumn::NaN); !s) {
          return s.error();
        }
        const TrainingTriplets seen = v.adapt ? mappedTrainingTriplets(*v.train, *map) : trainingTriplets(*v.train);
        if (auto s = evaluate(*test, *scores, *onto, testBinding, &seen, eval, arch + " / " + v.name, report); !s) return s.error();
        if (o.implied != ImpliedTriplets::Free)
          if (auto s = evaluate(*test, *scores, *onto, testBinding, &seen, freeImplied, arch + " / " + v.name, report); !s) return s.error();
        // The qualitative page: the first seed's filtered + augmented models, a few test images.
        if (si == 0 && v.name == "filtered+augmented" && writer) {
          qualitative += "## " + arch + " (filtered + augmented)\n\n| image | baseline (top 16, k = 1) | OG-SGG, axioms (top 16, k = 1) |\n|---|---|---|\n";
          for (int i = 0; i < o.qualitativeImages && i < static_cast<int>(test->images.size()); ++i) {
            const SceneGraph& g = test->images[static_cast<size_t>(i)];
            // What the studio's predict view shows for the image (the same comparison and renderer).
            const ImageComparison c = compareImage(*onto, *test, g, scores->images.at(g.id), 16, 1, PostLevel::Axioms, o.semantics);
            const std::string stem = arch + "-" + g.id;
            const ComparisonLayouts layouts = layoutComparison(*test, g, c);
            for (const auto& [which, layout] : {std::pair{"baseline", &layouts.baseline}, std::pair{"ogsgg", &layouts.ogsgg}}) {
              for (const auto& [ext, bytes] : {std::pair{".dot", &layout->dot}, std::pair{".svg", &layout->svg}})
                if (auto s = writeFileAtomic((fs::path(o.outDir) / "graphs" / (stem + "-" + std::string(which) + ext)).string(), *bytes); !s) return s.error();
            }
            qualitative += "| " + g.id + " | ![](graphs/" + stem + "-baseline.svg) | ![](graphs/" + stem + "-ogsgg.svg) |\n";
          }
          qualitative += "\nGreen: in the annotation; red: not; dashed grey: implied by the ontology (not counted towards K); dotted orange (baseline): pruned by OG-SGG.\n\n";
        }
      }
    result.reports.push_back(std::move(report));
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  ExperimentReportInput in;
  in.options = &o;
  in.reports = &result.reports;
  in.statsTable = statsText;
  in.testName = testName;
  in.testImages = test->images.size();
  in.seconds = result.seconds;
  auto built = buildExperimentReport(in);
  if (!built) return built.error();
  const std::string md = built->markdown, csv = built->csv;
  const std::string jsonText = built->json;
  const fs::path out(o.outDir);
  if (!writer) return result;
  if (auto s = writeFileAtomic((out / "results.md").string(), md); !s) return s.error();
  if (auto s = writeFileAtomic((out / "results.csv").string(), csv); !s) return s.error();
  if (auto s = writeFileAtomic((out / "results.json").string(), jsonText); !s) return s.error();
  if (auto s = writeFileAtomic((out / "stats.md").string(), statsText); !s) return s.error();
  if (auto s = writeFileAtomic((out / "qualitative.md").string(), "# Baseline and OG-SGG graphs of test images\n\n" + qualitative); !s) return s.error();
  return result;
}

}  // namespace ogsgg
