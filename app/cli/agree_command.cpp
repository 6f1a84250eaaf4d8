// `ogsgg agree` and `ogsgg merge`: several annotations of the same images compared (boxes, classes, triplets, with the
// ontology's inverse, symmetric and sub-property axioms in mind) and merged into one dataset (core/curate/agreement.h).
// Each input is a dataset file (its annotator named by the file's stem) or a Label Studio export, whose annotators
// (completed_by) each count as one.

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli/command_error.h"
#include "app/cli/command_list.h"
#include "app/cli/command_module.h"
#include "app/cli/progress_bar.h"
#include "app/cli/semantics_option.h"
#include "core/curate/agreement.h"
#include "core/curate/agreement_report.h"
#include "core/scene/formats/dataset_format.h"
#include "core/scene/formats/label_studio.h"

namespace ogsgg::cli {
namespace {

struct Options {
  std::string ontology, output, conflicts, semantics = "restrictions", policy = "majority";
  std::vector<std::string> inputs;
  AgreementOptions agreement;
  size_t show = 20;
  int threads = 0;
};

/** Every annotator of the inputs, named by file stem or by completed_by (with the stem when two files share a name). */
Result<std::vector<AnnotatorDataset>> readAnnotators(const std::vector<std::string>& inputs) {
  std::vector<AnnotatorDataset> all;
  std::vector<std::string> from;
  std::vector<std::filesystem::path> seen;
  for (const std::string& path : inputs) {
    std::error_code ec;
    const std::filesystem::path same = std::filesystem::weakly_canonical(path, ec);
    if (!ec && std::find(seen.begin(), seen.end(), same) != seen.end())
      return makeFileError(path, "is given twice: the same annotations would count as two annotators");
    seen.push_back(same);
    const DatasetFormat* format = datasetFormatFor(path);
    const std::string stem = std::filesystem::path(path).stem().string();
    if (format && format->name() == "label-studio") {
      auto read = readLabelStudioAnnotators(path);
      if (!read) return read.error();
      for (AnnotatorDataset& a : *read) all.push_back(std::move(a)), from.push_back(stem);
    } else {
      auto read = readDataset(path);
      if (!read) return read.error();
      all.push_back({stem, std::move(read).value()});
      from.push_back(stem);
    }
  }
  // Names must tell the annotators apart: a name given twice is qualified by its file, then by its position.
  for (size_t i = 0; i < all.size(); ++i)
    for (size_t k = 0; k < all.size(); ++k)
      if (k != i && all[k].annotator == all[i].annotator) {
        for (size_t x = 0; x < all.size(); ++x)
          if (all[x].annotator == all[i].annotator && x != i && from[x] != all[x].annotator) all[x].annotator = from[x] + ":" + all[x].annotator;
        if (from[i] != all[i].annotator) all[i].annotator = from[i] + ":" + all[i].annotator;
      }
  for (size_t i = 0; i < all.size(); ++i)
    for (size_t k = i + 1; k < all.size(); ++k)
      if (all[k].annotator == all[i].annotator) all[k].annotator += " (" + std::to_string(k + 1) + ")";
  return all;
}

Result<Ontology> loadFor(const Options& o) { return Ontology::load(o.ontology); }

/** An output must not be one of the inputs (nor two outputs one file). */
Status checkOutputs(const std::vector<std::string>& inputs, const std::vector<std::string>& outputs) {
  auto same = [](const std::string& a, const std::string& b) {
    std::error_code e1, e2;
    const auto x = std::filesystem::weakly_canonical(a, e1), y = std::filesystem::weakly_canonical(b, e2);
    return !e1 && !e2 && x == y;
  };
  for (size_t i = 0; i < outputs.size(); ++i) {
    if (outputs[i].empty()) continue;
    for (const std::string& in : inputs)
      if (same(outputs[i], in)) return makeFileError(outputs[i], "is one of the annotations read: it would be overwritten");
    for (size_t k = i + 1; k < outputs.size(); ++k)
      if (!outputs[k].empty() && same(outputs[i], outputs[k])) return makeFileError(outputs[i], "is given for two outputs");
  }
  return okStatus();
}

/** The ontology and every annotator of the inputs (two or more), and the options set for a run called `work`. */
struct Loaded {
  Ontology ontology;
  std::vector<AnnotatorDataset> annotators;
};
Result<Loaded> load(Options& o, const char* work, const std::string& needs) {
  auto onto = loadFor(o);
  if (!onto) return onto.error();
  auto annotators = readAnnotators(o.inputs);
  if (!annotators) return annotators.error();
  if (annotators->size() < 2) return makeError(o.inputs[0] + " holds one annotator's annotation only: " + needs + " needs two or more");
  o.agreement.semantics = o.semantics == "paper" ? Semantics::Paper : Semantics::Restrictions;
  o.agreement.run = {o.threads, progressBar(work)};
  return Loaded{std::move(onto).value(), std::move(annotators).value()};
}

bool reportName(const std::string& path) { return path.ends_with(".md") || path.ends_with(".json") || path.ends_with(".csv"); }

int runAgree(Options o) {
  const auto start = std::chrono::steady_clock::now();
  if (o.inputs.size() < 1) return fail(makeError("give the annotations to compare: two or more datasets, or a Label Studio export"));
  if (auto s = checkOutputs(o.inputs, {o.output}); !s) return fail(s.error());
  if (!o.output.empty() && !reportName(o.output))
    return fail(makeFileError(o.output, "is not a .md, .json or .csv name: agreement reports are written as one of those"));
  auto in = load(o, "agree", "agreement");
  if (!in) return fail(in.error());
  auto report = measureAgreement(in->annotators, in->ontology, o.agreement);
  if (!report) return fail(report.error());
  if (!o.output.empty())
    if (auto s = writeAgreement(*report, o.output); !s) return fail(s.error());
  std::cout << agreementMarkdown(*report) << std::flush;
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "compared " << in->annotators.size() << " annotators on " << report->images << " images in " << secs << " s"
            << (o.output.empty() ? "" : ", written to " + o.output) << "\n";
  return 0;
}

int runMerge(Options o) {
  const auto start = std::chrono::steady_clock::now();
  auto policy = parseMergePolicy(o.policy);
  if (!policy) return fail(policy.error());
  // Every output checked before anything is written.
  if (auto s = checkOutputs(o.inputs, {o.output, o.conflicts}); !s) return fail(s.error());
  if (!o.conflicts.empty() && !reportName(o.conflicts))
    return fail(makeFileError(o.conflicts, "is not a .md, .json or .csv name: the conflicts are written as one of those"));
  if (const std::string ext = std::filesystem::path(o.output).extension().string(); ext == ".md" || ext == ".csv" || ext == ".txt")
    return fail(makeFileError(o.output, "is the name of a report, not of a dataset (.json, .json.xz, or a folder for TERESA)"));
  auto in = load(o, "merge", "a merge");
  if (!in) return fail(in.error());
  auto merged = mergeAnnotations(in->annotators, in->ontology, *policy, o.agreement);
  if (!merged) return fail(merged.error());
  if (auto s = writeDataset(merged->merged, o.output); !s) return fail(s.error());
  if (!o.conflicts.empty())
    if (auto s = writeConflicts(merged->conflicts, *policy, o.conflicts); !s) return fail(s.error());
  std::cout << conflictsMarkdown(merged->conflicts, *policy, o.show) << std::flush;
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "merged " << in->annotators.size() << " annotators' " << merged->merged.images.size() << " images (" << mergePolicyName(*policy)
            << ") into " << o.output << ": " << merged->conflicts.size() << " differences decided in " << secs << " s\n";
  return 0;
}

void addCommon(CLI::App* cmd, Options& o) {
  cmd->add_option("--ontology", o.ontology, "OWL ontology (its inverse, symmetric and sub-property axioms)")->required();
  cmd->add_option("annotations", o.inputs, "datasets of the same images, one per annotator, or Label Studio exports (each annotator counts)")
      ->required();
  cmd->add_option("--iou", o.agreement.iou, "boxes match at this IoU or more (default 0.5)")->check(CLI::Range(0.0, 1.0));
  cmd->add_flag("--class-aware", o.agreement.classAware, "match only boxes of the same class");
  addSemanticsOption(cmd, o.semantics);
  cmd->add_option("--threads", o.threads, "worker threads (default: every core)");
}

}  // namespace

void addAgreeCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("agree", commandSummary("agree"));
  addCommon(cmd, *o);
  cmd->add_option("-o,--output", o->output, "the report: .md, .json (everything) or .csv (per image)");
  cmd->callback([o, &exitCode] { exitCode = runAgree(*o); });
}

void addMergeCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("merge", commandSummary("merge"));
  addCommon(cmd, *o);
  cmd->add_option("--policy", o->policy, "majority (default), union or intersection")->check(CLI::IsMember({"majority", "union", "intersection"}));
  cmd->add_option("-o,--output", o->output, "the merged dataset (any writable format, by its name)")->required();
  cmd->add_option("--conflicts", o->conflicts, "every difference and what the policy decided: .md, .json or .csv");
  cmd->add_option("--show", o->show, "differences printed (default 20; 0: all)");
  cmd->callback([o, &exitCode] { exitCode = runMerge(*o); });
}

}  // namespace ogsgg::cli

OGSGG_COMMAND_MODULE(ogsgg::cli::addAgreeCommand, ogsgg::cli::addMergeCommand)
