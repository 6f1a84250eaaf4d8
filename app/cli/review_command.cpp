// `ogsgg review` and `ogsgg rank`: the review queue of likely annotation errors (core/curate/review.h), ranked, with evidence; with
// --manifest, how well it finds the errors a synthetic annotation was given (`ogsgg synth --noise`); which image of a
// pool to annotate next (core/curate/acquisition.h).

#include <chrono>
#include <iostream>
#include <memory>

#include "app/cli/command_error.h"
#include "app/cli/command_list.h"
#include "app/cli/command_module.h"
#include "app/cli/model_commands.h"
#include "app/cli/progress_bar.h"
#include "app/cli/semantics_option.h"
#include "core/curate/acquisition.h"
#include "core/curate/dismissed_findings.h"
#include "core/curate/review.h"
#include "core/curate/review_report.h"
#include "core/curate/review_scoring.h"
#include "core/model/model_scores.h"
#include "core/scene/formats/dataset_format.h"
#include "core/scene/image_files.h"

namespace ogsgg::cli {

namespace {

// The model's scores on a dataset's boxes: the model run on them (--model), or a score file (--scores); columns in the
// dataset's predicate order (a predicate the model lacks is NaN).
Result<ScoreSet> scoresFor(const Dataset& ds, const std::string& datasetPath, const std::string& modelPath, const std::string& scoresPath,
                           const std::string& vectorsPath, const std::string& images, int threads) {
  if (modelPath.empty()) return readScoresFor(scoresPath, ds, {MissingColumn::NaN, true});
  auto model = SceneGraphModel::load(modelPath);
  if (!model) return model.error();
  auto vectors = SemanticVectors::load(vectorsPath);
  if (!vectors) return vectors.error();
  auto predicted = predictDataset(*model, ds, *vectors, {{threads, progressBar("predict")}, images.empty() ? imagesDirBeside(datasetPath) : images});
  if (!predicted) return predicted.error();
  if (auto s = fitScores(*predicted, ds, modelPath, {MissingColumn::NaN, true}); !s) return s.error();
  return predicted;
}

struct Options {
  std::string ontology, dataset, names, model, scores, vectors = defaultVectorsPath(), proposals, output, manifest, images, dismissed;
  std::string semantics = "restrictions";
  ReviewOptions review;
  size_t show = 20;
  int threads = 0;
};

int run(Options o) {
  if (!o.model.empty() && !o.scores.empty()) return fail(makeError("give --model or --scores, not both"));
  const auto start = std::chrono::steady_clock::now();
  auto onto = Ontology::load(o.ontology);
  if (!onto) return fail(onto.error());
  DatasetReadOptions r;
  r.namesPath = o.names;
  r.split = DatasetSplit::All;
  auto ds = readDataset(o.dataset, r);
  if (!ds) return fail(ds.error());
  std::optional<ScoreSet> scores;
  if (!o.model.empty() || !o.scores.empty()) {
    auto s = scoresFor(*ds, o.dataset, o.model, o.scores, o.vectors, o.images, o.threads);
    if (!s) return fail(s.error());
    scores = std::move(s).value();
  }
  std::optional<Dataset> proposals;
  if (!o.proposals.empty()) {
    auto read = readDataset(o.proposals);
    if (!read) return fail(read.error());
    proposals = std::move(read).value();
  }
  o.review.semantics = o.semantics == "paper" ? Semantics::Paper : Semantics::Restrictions;  // CLI11 checked the name
  o.review.run = {o.threads, progressBar("review")};
  std::optional<DismissedFindings> dismissed;
  if (!o.dismissed.empty()) {
    auto read = DismissedFindings::read(o.dismissed);
    if (!read) return fail(read.error());
    dismissed = std::move(read).value();
  }
  auto report = reviewDataset(*ds, *onto, scores ? &*scores : nullptr, proposals ? &*proposals : nullptr, o.review);
  if (!report) return fail(report.error());
  size_t left = 0;
  const ReviewReport shown = dismissed ? dismissed->without(*report, *ds, &left) : *report;
  if (!o.output.empty())
    if (auto s = writeReview(shown, *ds, o.output); !s) return fail(s.error());
  std::cout << reviewMarkdown(shown, *ds, o.show);
  if (!o.manifest.empty()) {
    auto manifest = readManifest(o.manifest, *ds);
    if (!manifest) return fail(manifest.error());
    std::cout << "\n## Against the manifest (" << o.manifest << ")\n\n"
              << manifestScoreMarkdown(scoreAgainstManifest(*report, *manifest, *ds, *onto, o.review.semantics));
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "reviewed " << ds->images.size() << " images: " << shown.findings.size() << " findings"
            << (dismissed ? " (" + std::to_string(left) + " dismissed left out)" : std::string()) << " in " << secs << " s"
            << (o.output.empty() ? "" : ", written to " + o.output) << "\n";
  return 0;
}

struct RankOptions {
  std::string ontology, pool, annotated, model, scores, vectors = defaultVectorsPath(), output, images, policy = "combined";
  std::string semantics = "restrictions";
  size_t count = 0;
  int pairs = 20, threads = 0;
  unsigned seed = 1;
};

int runRank(const RankOptions& o) {
  if (o.model.empty() == o.scores.empty()) return fail(makeError("give --model or --scores (one of them)"));
  const auto start = std::chrono::steady_clock::now();
  auto policy = parseAcquisitionPolicy(o.policy);
  if (!policy) return fail(policy.error());
  auto onto = Ontology::load(o.ontology);
  if (!onto) return fail(onto.error());
  DatasetReadOptions r;
  r.split = DatasetSplit::All;
  auto pool = readDataset(o.pool, r);
  if (!pool) return fail(pool.error());
  auto annotated = readDataset(o.annotated, r);
  if (!annotated) return fail(annotated.error());
  auto scores = scoresFor(*pool, o.pool, o.model, o.scores, o.vectors, o.images, o.threads);
  if (!scores) return fail(scores.error());
  AcquisitionOptions a;
  a.policy = *policy;
  a.pairs = o.pairs;
  a.seed = o.seed;
  a.semantics = o.semantics == "paper" ? Semantics::Paper : Semantics::Restrictions;
  a.run = {o.threads, progressBar("rank")};
  auto ranking = rankPool(*pool, *scores, *annotated, *onto, a);
  if (!ranking) return fail(ranking.error());
  const size_t shown = o.count ? std::min(o.count, ranking->size()) : ranking->size();
  if (!o.output.empty()) {
    if (auto s = writeRanking(*ranking, *pool, o.output, o.count); !s) return fail(s.error());
  } else {
    for (size_t i = 0; i < shown; ++i) std::cout << pool->images[(*ranking)[i].image].id << "\n";
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "ranked " << pool->images.size() << " images by " << o.policy << " in " << secs << " s"
            << (o.output.empty() ? "" : "; the first " + std::to_string(shown) + " written to " + o.output) << "\n";
  return 0;
}

}  // namespace

void addRankCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<RankOptions>();
  CLI::App* cmd = app.add_subcommand("rank", commandSummary("rank"));
  cmd->add_option("--ontology", o->ontology, "OWL ontology")->required();
  cmd->add_option("--pool", o->pool, "the images to choose from, with their boxes (any readable format)")->required();
  cmd->add_option("--annotated", o->annotated, "the set annotated so far (coverage counts its triplets)")->required();
  cmd->add_option("--model", o->model, "run this model (.safetensors) on the pool's boxes");
  cmd->add_option("--scores", o->scores, "or its scores on the pool (zip of <image id>.npy, or JSON)");
  cmd->add_option("--vectors", o->vectors, "word vectors for --model (default: the shipped WordNet vectors)");
  cmd->add_option("--images", o->images, "VRD-RANS --model: folder of the pool's images (default: images/ beside it)");
  cmd->add_option("--policy", o->policy, "uncertainty, entropy, coverage, disagreement, combined (default) or random")
      ->check(CLI::IsMember({"uncertainty", "entropy", "coverage", "disagreement", "combined", "random"}));
  cmd->add_option("-n", o->count, "the first N (default: all)");
  cmd->add_option("--pairs", o->pairs, "the most likely pairs of each image looked at (default 20)")->check(CLI::Range(1, 1000000));
  cmd->add_option("--seed", o->seed, "random: the shuffle's seed");
  cmd->add_option("-o,--output", o->output, "order.txt (an image id a line) or .csv (with each policy's value); default: ids on stdout");
  addSemanticsOption(cmd, o->semantics);
  cmd->add_option("--threads", o->threads, "worker threads (default: every core)");
  cmd->callback([o, &exitCode] { exitCode = runRank(*o); });
}

void addReviewCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("review", commandSummary("review"));
  cmd->add_option("--ontology", o->ontology, "OWL ontology")->required();
  cmd->add_option("--dataset", o->dataset, "the annotated dataset to review (any readable format)")->required();
  cmd->add_option("--names", o->names, "names file of an og-sgg JSON dataset");
  cmd->add_option("--model", o->model, "run this model (.safetensors) on the dataset's boxes");
  cmd->add_option("--scores", o->scores, "or its scores (zip of <image id>.npy, or JSON); neither: violations, expected relations and duplicate boxes only");
  cmd->add_option("--vectors", o->vectors, "word vectors for --model (default: the shipped WordNet vectors)");
  cmd->add_option("--images", o->images, "VRD-RANS --model: folder of the images (default: images/ beside the dataset)");
  cmd->add_option("--proposals", o->proposals, "a detector's boxes (ogsgg detect's dataset): box-class findings where it sees another class");
  cmd->add_option("-o,--output", o->output, "the whole queue: .json, .csv or .md");
  cmd->add_option("--dismissed", o->dismissed,
                  "leave out the findings this file lists (the studio keeps a dataset's dismissals in DATASET.dismissed.json)");
  cmd->add_option("--manifest", o->manifest, "the noise manifest of `ogsgg synth --noise`: how well the review finds its errors (AP, recall)");
  cmd->add_option("--show", o->show, "findings printed (default 20; the output file holds all)");
  cmd->add_option("--missing-min", o->review.missingMinScore,
                  "missing: the share of annotated triplets an unannotated one must score above (default 0.25)")
      ->check(CLI::Range(0.0, 1.0));
  cmd->add_option("--missing-per-image", o->review.missingPerImage, "missing: at most this many an image, the best (default 20; 0: no limit)")->check(CLI::Range(0, 100000));
  cmd->add_option("--duplicate-iou", o->review.duplicateIou, "duplicate-box: IoU of two boxes of a class (default 0.9)")->check(CLI::Range(0.0, 1.0));
  addSemanticsOption(cmd, o->semantics);
  cmd->add_option("--threads", o->threads, "worker threads (default: every core)");
  cmd->callback([o, &exitCode] { exitCode = run(*o); });
}

}  // namespace ogsgg::cli

OGSGG_COMMAND_MODULE(ogsgg::cli::addReviewCommand, ogsgg::cli::addRankCommand)
