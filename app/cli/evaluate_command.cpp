#include "app/cli/evaluate_command.h"

#include "app/cli/command_error.h"
#include "app/cli/semantics_option.h"
#include "app/cli/command_list.h"
#include "app/cli/command_module.h"

#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli/model_commands.h"
#include "core/scene/image_files.h"
#include "app/cli/progress_bar.h"
#include "core/model/model_scores.h"
#include "core/util/json_document.h"
#include "core/eval/detection_recall.h"
#include "core/eval/evaluation.h"
#include "core/pipeline/predicate_map.h"
#include "core/scene/formats/dataset_format.h"
#include "core/pipeline/model_predictions.h"
#include "core/scores/sgb_predictions.h"
#include "core/util/atomic_file.h"
#include "core/util/text.h"

namespace ogsgg::cli {
namespace {

struct Options {
  std::string ontology, test, scores, model, vectors, train, names, trainNames, images;
  std::string predicateMap, mapName = "teresa", sourceNames;
  std::string post = "none,constraints,axioms";
  std::string Ks = "20,50,100", ks = "1,P";
  std::string divisor = "min";
  std::string implied = "free";
  std::string semantics = "restrictions";
  std::string variant;
  std::string output;
  std::string detections, detectionNames;
  std::string predictions, predictionInfo, classMap;
  double iou = 0.5;
  int maxDetections = kDefaultMaxDetections, maxObjects = kDefaultMaxObjects;
  int threads = 0;
};

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    item = trim(item);
    if (!item.empty()) out.push_back(item);
  }
  return out;
}

constexpr int kAllPredicates = -1;  // "P" in --k, resolved once the test set is read

Result<std::vector<int>> intList(const std::string& text, const char* option, bool allowP) {
  std::vector<int> out;
  for (const std::string& item : splitList(text)) {
    if (item == "P" && allowP) {
      out.push_back(kAllPredicates);
      continue;
    }
    try {
      size_t used = 0;
      const int v = std::stoi(item, &used);
      if (used != item.size() || v < 1) throw std::invalid_argument(item);
      out.push_back(v);
    } catch (...) {
      return makeError(std::string(option) + ": \"" + item + "\" is not a positive integer" + (allowP ? " or P" : ""));
    }
  }
  if (out.empty()) return makeError(std::string(option) + " is empty");
  return out;
}

Result<std::vector<std::string>> sourcePredicateNames(const Options& o, const ScoreSet& scores) {
  if (!scores.predicates.empty()) return scores.predicates;
  if (o.sourceNames.empty())
    return makeError("--predicate-map needs the score columns' predicate names: --source-names NAMES.json (the training set's names file)");
  std::string text;
  if (!readTextFile(o.sourceNames, text)) return makeFileError(o.sourceNames, readProblem(o.sourceNames));
  auto j = parseJsonDocument(text, o.sourceNames);
  if (!j) return j.error();
  try {
    return j->at("rels").get<std::vector<std::string>>();
  } catch (const std::exception& e) {
    return makeFileError(o.sourceNames, "is not an og-sgg names file with \"rels\": " + jsonAccessError(e));
  }
}

// SGDet beside predicate detection: the model run on the detector's boxes, matched to the annotation by IoU.
using Predict = std::function<Result<ScoreSet>(const Dataset&)>;

Result<DetectionRecallReport> detectionRecall(const Options& o, const EvaluationOptions& evaluation, const Ontology& onto, const Dataset& test,
                                              const Predict& predict) {
  DatasetReadOptions r;
  r.namesPath = o.detectionNames;
  auto detections = readDataset(o.detections, r);
  if (!detections) return detections.error();
  detections->predicates = test.predicates;
  const size_t trimmed = keepMostConfident(*detections, o.maxDetections);
  auto scores = predict(*detections);
  if (!scores) return scores.error();
  if (auto fitted = fitScores(*scores, *detections, o.model); !fitted) return fitted.error();
  DetectionRecallOptions d;
  d.levels = evaluation.levels;
  d.Ks = evaluation.Ks;
  d.k = evaluation.ks.front();
  d.iou = o.iou;
  d.implied = evaluation.implied;
  d.semantics = evaluation.semantics;
  auto report = evaluateDetections(test, *detections, *scores, onto, d);
  if (report) {
    report->maxDetections = o.maxDetections;
    report->trimmed = trimmed;
  }
  return report;
}

// The SGDet table after the report: Markdown and text as a second table, JSON as a "sgdet" member; CSV has one table only.
Status appendDetectionRecall(std::string& file, const DetectionRecallReport& r, ReportFormat format) {
  if (file.empty() || format == ReportFormat::Csv) return okStatus();
  if (format != ReportFormat::Json) {
    file += "\n" + formatDetectionRecall(r, format);
    return okStatus();
  }
  nlohmann::json j = nlohmann::json::parse(file, nullptr, false);
  if (j.is_discarded()) return makeError("internal: the JSON report does not parse");
  nlohmann::json rows = nlohmann::json::array();
  for (const DetectionRecallRow& row : r.rows) {
    nlohmann::json jr{{"post", postLevelName(row.level)}, {"metrics", nlohmann::json::array()}};
    for (int K : r.Ks) jr["metrics"].push_back({{"K", K}, {"R", row.recall.at(K)}, {"mR", row.meanRecall.at(K)}});
    rows.push_back(std::move(jr));
  }
  j["sgdet"] = {{"k", r.k}, {"iou", r.iou}, {"images", r.images}, {"images_without_detections", r.withoutDetections},
                {"max_detections", r.maxDetections}, {"images_trimmed", r.trimmed}, {"rows", rows}};
  file = j.dump(1) + "\n";
  return okStatus();
}

// SGDet of a model's own output (Scene-Graph-Benchmark's custom_prediction.json): its boxes and pair scores,
// matched to the annotation by IoU at every post-processing level.
int runPredictions(const Options& o, const EvaluationOptions& evaluation, const Ontology& onto, const Dataset& test) {
  if (!o.scores.empty() || !o.model.empty() || !o.detections.empty())
    return fail(makeError("--predictions is a model's output with its own boxes: give it without --scores, --model or --detections"));
  // The model's names, where they are not the test set's: through a predicate map and a class map.
  std::vector<std::string> notes;
  auto predictions = readModelPredictions({o.predictions, o.predictionInfo, o.predicateMap, o.classMap, o.mapName}, onto, test.predicates, &notes);
  if (!predictions) return fail(predictions.error());
  for (const std::string& n : notes) std::cerr << "ogsgg: note: " << n << "\n";
  DetectionRecallOptions d;
  d.levels = evaluation.levels;
  d.Ks = evaluation.Ks;
  d.k = evaluation.ks.front() == kAllPredicates ? test.predicates.size() : evaluation.ks.front();
  d.iou = o.iou;
  d.implied = evaluation.implied;
  d.semantics = evaluation.semantics;
  auto report = evaluateDetections(test, predictions->detections, predictions->scores, onto, d);
  if (!report) return fail(report.error());
  std::cout << formatDetectionRecall(*report, ReportFormat::Text);
  if (!o.output.empty()) {
    std::string file;
    const ReportFormat format = reportFormatFor(o.output);
    if (format == ReportFormat::Json) {
      file = "{}";
      if (auto s = appendDetectionRecall(file, *report, format); !s) return fail(s.error());
    } else {
      file = formatDetectionRecall(*report, format);
    }
    if (auto s = writeFileAtomic(o.output, file); !s) return fail(s.error());
    std::cerr << "wrote " << o.output << "\n";
  }
  return 0;
}

int run(const Options& o) {
  if (!o.detections.empty() && o.model.empty()) return fail(makeError("--detections needs --model: the model is run on the detected boxes"));
  EvaluationOptions options;
  options.levels.clear();
  for (const std::string& name : splitList(o.post)) {
    auto level = parsePostLevel(name);
    if (!level) return fail(level.error());
    options.levels.push_back(*level);
  }
  auto Ks = intList(o.Ks, "--K", false);
  if (!Ks) return fail(Ks.error());
  auto ks = intList(o.ks, "--k", true);
  if (!ks) return fail(ks.error());
  options.Ks = *Ks;
  options.ks = *ks;
  options.divisor = o.divisor == "gt" ? RecallDivisor::Gt : RecallDivisor::MinKGt;
  auto implied = parseImplied(o.implied);
  if (!implied) return fail(implied.error());
  options.implied = *implied;
  options.semantics = o.semantics == "paper" ? Semantics::Paper : Semantics::Restrictions;  // CLI11 checked the name
  options.run = {o.threads, progressBar("evaluate")};

  auto onto = Ontology::load(o.ontology);
  if (!onto) return fail(onto.error());
  DatasetReadOptions readOptions;
  readOptions.namesPath = o.names;
  readOptions.split = DatasetSplit::Test;
  auto test = readDataset(o.test, readOptions);
  if (!test) return fail(test.error());
  if (!o.predictions.empty()) return runPredictions(o, options, *onto, *test);
  if (o.scores.empty() == o.model.empty()) return fail(makeError("give --scores, --model or --predictions (one of them)"));
  // The model and its vectors, loaded once: for the test set's boxes and, with --detections, the detected ones.
  std::optional<SceneGraphModel> model;
  std::optional<SemanticVectors> vectors;
  if (!o.model.empty()) {
    auto m = SceneGraphModel::load(o.model);
    if (!m) return fail(m.error());
    auto v = SemanticVectors::load(o.vectors.empty() ? defaultVectorsPath() : o.vectors);
    if (!v) return fail(v.error());
    model.emplace(std::move(m).value());
    vectors.emplace(std::move(v).value());
  }
  const Predict predict = [&](const Dataset& d) {
    return predictDataset(*model, d, *vectors,
                          {{o.threads, progressBar("predict")}, o.images.empty() ? imagesDirBeside(o.test) : o.images, nullptr, o.maxObjects});
  };
  auto scores = o.model.empty() ? readScores(o.scores) : predict(*test);
  if (!scores) return fail(scores.error());
  const int P = test->predicates.size();
  for (int& k : options.ks)
    if (k == kAllPredicates) k = P;

  if (!o.predicateMap.empty()) {
    // Scores over source predicates: adapt each table to the test set's (ontology) predicates.
    auto names = sourcePredicateNames(o, *scores);
    if (!names) return fail(names.error());
    auto table = readNameMap(o.predicateMap, o.mapName, "predicate_map");
    if (!table) return fail(table.error());
    auto map = PredicateMap::bind(*table, *onto, Vocabulary(*names));
    if (!map) return fail(map.error());
    if (auto s = adaptScores(*scores, map->sourcesOf(test->predicates), names->size(), test->predicates.names(), o.scores.empty() ? o.model : o.scores); !s)
      return fail(s.error());
  }
  // Named columns (a model's, a JSON file's) are put in the test set's order, and every table's shape checked.
  if (auto s = fitScores(*scores, *test, o.scores.empty() ? o.model : o.scores); !s) return fail(s.error());

  std::optional<TrainingTriplets> train;
  if (!o.train.empty()) {
    DatasetReadOptions tr;
    tr.namesPath = o.trainNames;
    auto trainSet = readDataset(o.train, tr);
    if (!trainSet) return fail(trainSet.error());
    train = trainingTriplets(*trainSet);
  }
  const SceneBinding binding = SceneBinding::bind(*onto, test->classes, test->predicates);
  for (const std::string& p : binding.problems) std::cerr << "ogsgg: vocabulary: " << p << "\n";
  EvaluationReport report;
  const std::string variant = !o.variant.empty() ? o.variant : std::filesystem::path(o.model.empty() ? o.scores : o.model).stem().string();
  if (auto s = evaluate(*test, *scores, *onto, binding, train ? &*train : nullptr, options, variant, report); !s) return fail(s.error());
  std::string text = formatReport(report, ReportFormat::Text), file = o.output.empty() ? "" : formatReport(report, reportFormatFor(o.output));
  if (!o.detections.empty()) {
    auto sgdet = detectionRecall(o, options, *onto, *test, predict);
    if (!sgdet) return fail(sgdet.error());
    text += "\n" + formatDetectionRecall(*sgdet, ReportFormat::Text);
    if (auto s = appendDetectionRecall(file, *sgdet, reportFormatFor(o.output)); !s) return fail(s.error());
  }
  std::cout << text;
  if (!o.output.empty()) {
    if (auto s = writeFileAtomic(o.output, file); !s) return fail(s.error());
    std::cerr << "wrote " << o.output << "\n";
  }
  return 0;
}

}  // namespace

void addEvaluateCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("evaluate", commandSummary("evaluate"));
  cmd->add_option("--ontology", o->ontology, "OWL ontology")->required();
  cmd->add_option("--test", o->test, "annotated test set (any readable dataset; VG-SGG reads its test split)")->required();
  cmd->add_option("--names", o->names, "names file of an og-sgg JSON test set (default: beside it)");
  cmd->add_option("--scores", o->scores, "score file: zip of <image id>.npy (n(n-1) x P float32) or JSON");
  cmd->add_option("--model", o->model, "or run this model (.safetensors) on the test set's boxes");
  cmd->add_option("--vectors", o->vectors, "word vectors for --model (default: the shipped WordNet vectors)");
  cmd->add_option("--images", o->images, "VRD-RANS --model: folder of the images (default: images/ beside the dataset)");
  cmd->add_option("--predicate-map", o->predicateMap, "scores are over source predicates: adapt them through this map (TOML)");
  cmd->add_option("--map-name", o->mapName, "which [<name>.predicate_map] (default: teresa)");
  cmd->add_option("--source-names", o->sourceNames, "names file whose \"rels\" name the score columns (with --predicate-map)");
  cmd->add_option("--post", o->post, "post-processing levels, comma-separated: none, constraints, axioms (one row each)");
  cmd->add_option("--implied", o->implied,
                  "axioms level: the implied inverse / symmetric triplets are matched without taking a place in the top K "
                  "(free, the default, as the paper's figures), take a place like any triplet (count), or are not added (none)")
      ->check(CLI::IsMember({"free", "count", "none"}));
  addSemanticsOption(cmd, o->semantics);
  cmd->add_option("--train", o->train, "training set, for zR@K (triplet class combinations never seen in training)");
  cmd->add_option("--train-names", o->trainNames, "names file of the training set (default: beside it)");
  cmd->add_option("--K", o->Ks, "top-K values (default 20,50,100)");
  cmd->add_option("--k", o->ks, "graph constraints: predicates kept per pair (default 1,P)");
  cmd->add_option("--divisor", o->divisor, "recall divisor: min = min(K, |GT|) as the paper, gt = |GT|")->check(CLI::IsMember({"min", "gt"}));
  cmd->add_option("--variant", o->variant, "row name (default: the score file's name)");
  cmd->add_option("-o,--output", o->output, "also write the report: .md, .csv, .json or text");
  cmd->add_option("--predictions", o->predictions,
                  "SGDet of a model's own output: Scene-Graph-Benchmark's custom_prediction.json (boxes, labels, pair scores)");
  cmd->add_option("--prediction-info", o->predictionInfo, "its custom_data_info.json (default: beside it)");
  cmd->add_option("--class-map", o->classMap, "--predictions: TOML with [<name>.class_map] (ontology class = [the model's classes])");
  cmd->add_option("--detections", o->detections, "also SGDet: run --model on these detected boxes (ogsgg detect's dataset) and match by IoU");
  cmd->add_option("--detection-names", o->detectionNames, "names file of the detections (default: beside them)");
  cmd->add_option("--iou", o->iou, "SGDet: box overlap for a match (default 0.5)");
  cmd->add_option("--max-detections", o->maxDetections, "SGDet: the most confident detections kept per image (default 80)")
      ->check(CLI::Range(1, 100000));
  cmd->add_option("--max-objects", o->maxObjects,
                  "--model: an image with more boxes is an error (default 500: n(n-1) pairs are scored; 0 = no limit)")
      ->check(CLI::Range(0, 1000000));
  cmd->add_option("--threads", o->threads, "worker threads (default: every core)");
  cmd->callback([o, &exitCode] { exitCode = run(*o); });
}

}  // namespace ogsgg::cli

OGSGG_COMMAND_MODULE(ogsgg::cli::addEvaluateCommand)
