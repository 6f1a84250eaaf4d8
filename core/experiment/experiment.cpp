#include "core/experiment/experiment.h"

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>

#include <nlohmann/json.hpp>

#include "core/eval/post_processor.h"
#include "core/inspect/image_comparison.h"
#include "core/model/model_scores.h"
#include "core/ontology/scene_binding.h"
#include "core/pipeline/prepare.h"
#include "core/scene/formats/dataset_format.h"
#include "core/scene/image_files.h"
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

struct Stat {
  double mean = 0, sd = 0;
};
Stat stat(const std::vector<double>& v) {
  Stat s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v) s.sd += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(s.sd / static_cast<double>(v.size() - 1)) : 0;
  return s;
}

std::string fmt(double v, int digits = 1) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(digits);
  out << v;
  return out.str();
}

}  // namespace

Status ExperimentOptions::check() const {
  if (sourcePath.empty() == (synthImages == 0)) return makeError("give a source dataset or a number of synthetic images (one of them)");
  if (ontologyPath.empty() || predicateMapPath.empty() || testPath.empty() || outDir.empty())
    return makeError("the ontology, the predicate map, the test set and the output folder are all needed");
  if (architectures.empty() || seeds.empty()) return makeError("at least one architecture and one seed");
  for (const std::string& a : architectures)
    if (a != "simple-semantic" && a != "simple-semantic-positional" && a != "vrd-rans") return makeError("unknown architecture " + a);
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
  DatasetReadOptions testRead;
  testRead.split = DatasetSplit::Test;
  auto test = readDataset(o.testPath, testRead);
  if (!test) return test.error();
  auto table = readNameMap(o.predicateMapPath, o.mapName, "predicate_map");
  if (!table) return table.error();
  const SceneBinding testBinding = SceneBinding::bind(*onto, test->classes, test->predicates);

  ExperimentResult result;
  std::string statsText, qualitative;
  for (size_t si = 0; si < o.seeds.size(); ++si) {
    const unsigned seed = o.seeds[si];
    Result<Dataset> source = o.sourcePath.empty() ? Result<Dataset>(synth::SceneGenerator(synth::Profile::VgLike, seed).dataset(o.synthImages))
                                                  : readDataset(o.sourcePath);
    if (!source) return source.error();
    auto map = PredicateMap::bind(*table, *onto, source->predicates);
    if (!map) return map.error();
    const ClassBinding classes = ClassBinding::byLabel(*onto, source->classes);
    PrepareOptions p;
    p.seed = seed;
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
    for (const std::string& arch : o.architectures)
      for (const Variant& v : variants) {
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
        if (!o.sourcePath.empty())  // VRD-RANS: the source's images (every split keeps the source's image ids)
          t.trainImages = t.valImages = imagesDirBeside(o.sourcePath);
        auto weights = trainModel(*v.train, *v.val, *vectors, t);
        if (!weights) return weights.error();
        auto model = SceneGraphModel::fromTensors(*weights, tag);
        if (!model) return model.error();
        auto scores = predictDataset(*model, *test, *vectors, {{o.threads, {}}, {}, nullptr});
        if (!scores) return scores.error();
        if (v.adapt) {
          for (auto& [id, scoreTable] : scores->images) scoreTable = adaptScores(scoreTable, map->sourcesOf(test->predicates));
          scores->predicates = test->predicates.names();
        } else if (auto s = alignScores(*scores, test->predicates.names(), tag, MissingColumn::NaN); !s) {
          return s.error();
        }
        const TrainingTriplets seen = trainingTriplets(*v.train);
        if (auto s = evaluate(*test, *scores, *onto, testBinding, &seen, eval, arch + " / " + v.name, report); !s) return s.error();
        // The qualitative page: the first seed's filtered + augmented models, a few test images.
        if (si == 0 && v.name == "filtered+augmented" && writer) {
          qualitative += "## " + arch + " (filtered + augmented)\n\n| image | baseline (top 16, k = 1) | OG-SGG, axioms (top 16, k = 1) |\n|---|---|---|\n";
          for (int i = 0; i < o.qualitativeImages && i < static_cast<int>(test->images.size()); ++i) {
            const SceneGraph& g = test->images[static_cast<size_t>(i)];
            // What the studio's predict view shows for the image (the same comparison and renderer).
            const ImageComparison c = compareImage(*onto, *test, g, scores->images.at(g.id), 16, 1, PostLevel::Axioms);
            const std::string stem = arch + "-" + g.id;
            for (auto [which, drawing] : {std::pair{std::string("baseline"), drawingOf(*test, g, c.baseline, &c.pruned)},
                                          std::pair{std::string("ogsgg"), drawingOf(*test, g, c.ogsgg)}}) {
              const SceneGraphLayout layout = layoutSceneGraph(drawing);
              (void)writeFileAtomic((fs::path(o.outDir) / "graphs" / (stem + "-" + which + ".dot")).string(), layout.dot);
              (void)writeFileAtomic((fs::path(o.outDir) / "graphs" / (stem + "-" + which + ".svg")).string(), layout.svg);
            }
            qualitative += "| " + g.id + " | ![](graphs/" + stem + "-baseline.svg) | ![](graphs/" + stem + "-ogsgg.svg) |\n";
          }
          qualitative += "\nGreen: in the annotation; red: not; dashed grey: implied by the ontology (not counted towards K); dotted orange (baseline): pruned by OG-SGG.\n\n";
        }
      }
    result.reports.push_back(std::move(report));
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  // Every number, per seed (CSV, JSON), then mean ± sd per row (Markdown).
  const EvaluationReport& first = result.reports.front();
  const int P = test->predicates.size();
  std::string csv = "seed,variant,post,k,K,R,mR,zR\n";
  nlohmann::json json = nlohmann::json::array();
  for (size_t si = 0; si < result.reports.size(); ++si)
    for (const EvaluationRow& row : result.reports[si].rows)
      for (const auto& [k, byK] : row.values)
        for (const auto& [K, v] : byK) {
          csv += std::to_string(o.seeds[si]) + "," + row.variant + "," + postLevelName(row.level) + "," + std::to_string(k) + "," + std::to_string(K) + "," +
                 fmt(100 * v.recall, 3) + "," + fmt(100 * v.meanRecall, 3) + "," + fmt(100 * v.zeroShot, 3) + "\n";
          json.push_back({{"seed", o.seeds[si]}, {"variant", row.variant}, {"post", postLevelName(row.level)}, {"k", k}, {"K", K},
                          {"R", 100 * v.recall}, {"mR", 100 * v.meanRecall}, {"zR", 100 * v.zeroShot}});
        }
  auto values = [&](size_t row, int k, int K, double MetricValues::*field) {
    std::vector<double> v;
    for (const EvaluationReport& r : result.reports) v.push_back(100 * (r.rows.at(row).values.at(k).at(K).*field));
    return stat(v);
  };
  auto cell = [&](size_t row, int k, int K, double MetricValues::*field) {
    const Stat s = values(row, k, K, field);
    return result.reports.size() > 1 ? fmt(s.mean) + " ± " + fmt(s.sd) : fmt(s.mean);
  };
  std::string md = "# OG-SGG experiment: results\n\n";
  std::ostringstream setup;
  setup << "Source: " << (o.sourcePath.empty() ? "synthetic VG-like world, " + std::to_string(o.synthImages) + " images per seed" : o.sourcePath)
        << "; test: " << o.testPath << " (" << test->images.size() << " images); ontology: " << o.ontologyPath << "; predicate map: "
        << o.predicateMapPath << " [" << o.mapName << "].\n\nSeeds: ";
  for (size_t i = 0; i < o.seeds.size(); ++i) setup << (i ? ", " : "") << o.seeds[i];
  setup << ". Training: at most " << o.epochs << " epochs, AdamW lr " << o.learningRate << ", early stopping patience " << o.patience
        << ". Simple Semantic-Positional (and VRD-RANS) use the CPU-sized mask branch (32×32 masks, convolutions 32-64-32): the paper's "
           "64×64 96-128-64 branch would not fit this machine's time. Run time: "
        << fmt(result.seconds / 60.0) << " min. Values in %, mean ± standard deviation over the seeds where there are several.\n\n";
  md += setup.str() + "## Datasets (as the paper's Table 2; first seed)\n\n```\n" + statsText + "```\n\n## Predicate detection (as the paper's Table 3)\n\n";
  md += "| Model / training set | Post | R@20 k=1 | R@50 k=1 | R@100 k=1 | mR@20 k=1 | mR@50 k=1 | mR@100 k=1 | zR@20 k=1 | R@20 k=P | mR@20 k=P |\n";
  md += "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
  for (size_t r = 0; r < first.rows.size(); ++r) {
    const EvaluationRow& row = first.rows[r];
    md += "| " + row.variant + " | " + postLevelName(row.level) + " | " + cell(r, 1, 20, &MetricValues::recall) + " | " + cell(r, 1, 50, &MetricValues::recall) +
          " | " + cell(r, 1, 100, &MetricValues::recall) + " | " + cell(r, 1, 20, &MetricValues::meanRecall) + " | " +
          cell(r, 1, 50, &MetricValues::meanRecall) + " | " + cell(r, 1, 100, &MetricValues::meanRecall) + " | " + cell(r, 1, 20, &MetricValues::zeroShot) +
          " | " + cell(r, P, 20, &MetricValues::recall) + " | " + cell(r, P, 20, &MetricValues::meanRecall) + " |\n";
  }
  // What the numbers show: the paper's comparisons, measured.
  md += "\n## What the numbers show\n\n";
  auto rowOf = [&](const std::string& variant, PostLevel level) -> size_t {
    for (size_t r = 0; r < first.rows.size(); ++r)
      if (first.rows[r].variant == variant && first.rows[r].level == level) return r;
    return first.rows.size();
  };
  for (const std::string& arch : o.architectures) {
    auto r20 = [&](const std::string& v, PostLevel l) { return values(rowOf(arch + " / " + v, l), 1, 20, &MetricValues::recall).mean; };
    auto mr20 = [&](const std::string& v, PostLevel l) { return values(rowOf(arch + " / " + v, l), 1, 20, &MetricValues::meanRecall).mean; };
    const double base = r20("unmodified", PostLevel::None), ogsgg = r20("filtered+augmented", PostLevel::Constraints);
    const double baseM = mr20("unmodified", PostLevel::None), ogsggM = mr20("filtered+augmented", PostLevel::Constraints);
    md += "- **" + arch + "**: the unmodified source set without post-processing (the baseline) reaches R@20 " + fmt(base) + " / mR@20 " + fmt(baseM) +
          "; filtered + augmented with the constraints post-processing (the paper's OG-SGG) reaches " + fmt(ogsgg) + " / " + fmt(ogsggM) + " (" +
          (ogsgg >= base ? "+" : "") + fmt(ogsgg - base) + " / " + (ogsggM >= baseM ? "+" : "") + fmt(ogsggM - baseM) + " points). ";
    md += "Post-processing alone on the unmodified set: " + std::string(r20("unmodified", PostLevel::Constraints) >= base ? "+" : "") +
          fmt(r20("unmodified", PostLevel::Constraints) - base) + " (constraints), " +
          (r20("unmodified", PostLevel::Axioms) >= base ? "+" : "") + fmt(r20("unmodified", PostLevel::Axioms) - base) + " (axioms). ";
    md += "Filtering alone (no post-processing): " + std::string(r20("filtered", PostLevel::None) >= base ? "+" : "") + fmt(r20("filtered", PostLevel::None) - base) +
          "; augmentation on top: " + (r20("filtered+augmented", PostLevel::None) >= r20("filtered", PostLevel::None) ? "+" : "") +
          fmt(r20("filtered+augmented", PostLevel::None) - r20("filtered", PostLevel::None)) + ". ";
    md += ogsgg > base ? "This is the direction of the paper's finding (ontology-guided training and pruning beat the baseline on the robot set).\n"
                       : "This is not the direction of the paper's finding on this run.\n";
  }
  md += "\nThe axioms level also accepts the implied inverse / symmetric triplets without counting them towards K; on robot annotations "
        "that state both directions of some relations this raises R@K beyond what the constraints alone give.\n";
  md += "\nEvery number: `results.csv`, `results.json`; loss curves: `loss-*.png`; graphs of a few test images: [qualitative.md](qualitative.md).\n";
  const fs::path out(o.outDir);
  if (!writer) return result;
  if (auto s = writeFileAtomic((out / "results.md").string(), md); !s) return s.error();
  if (auto s = writeFileAtomic((out / "results.csv").string(), csv); !s) return s.error();
  if (auto s = writeFileAtomic((out / "results.json").string(), json.dump(1)); !s) return s.error();
  if (auto s = writeFileAtomic((out / "stats.md").string(), statsText); !s) return s.error();
  if (auto s = writeFileAtomic((out / "qualitative.md").string(), "# Baseline and OG-SGG graphs of test images\n\n" + qualitative); !s) return s.error();
  return result;
}

}  // namespace ogsgg
