#include "app/cli/dataset_command.h"

#include "app/cli/command_error.h"
#include "app/cli/semantics_option.h"
#include "app/cli/command_list.h"
#include "app/cli/command_module.h"

#include <cstring>
#include <filesystem>
#include <iostream>
#include <memory>

#include "app/cli/progress_bar.h"
#include "core/ontology/scene_binding.h"
#include "core/pipeline/prepare.h"
#include "core/scene/formats/gqa_tags.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/scene/formats/vgsgg_h5.h"
#include "core/util/atomic_file.h"
#include "core/util/text.h"

namespace ogsgg::cli {
namespace {

namespace fs = std::filesystem;

struct Options {
  std::vector<std::string> inputs;
  std::string output;
  std::string to;
  std::string names;
  std::string split = "train";
  std::string annotator;
  std::string dicts, imageData, gqa;
  std::string ontology, predicateMap, mapName = "teresa", classMap;
  std::vector<std::string> tags, withClasses, withoutClasses;
  std::string ambiguous = "all";
  bool enforce = false;
  bool noAugment = false;
  std::string semantics = "restrictions";
  Semantics semanticsValue() const { return semantics == "paper" ? Semantics::Paper : Semantics::Restrictions; }  // CLI11 checked the name
  double ratio = 0.1;
  unsigned seed = 3135134162u;
  int threads = 0;
};

Result<Dataset> load(const Options& o, const std::string& input) {
  DatasetReadOptions r;
  r.namesPath = o.names;
  r.split = o.split == "test" ? DatasetSplit::Test : o.split == "all" ? DatasetSplit::All : DatasetSplit::Train;
  r.annotator = o.annotator;
  r.dictsPath = o.dicts;
  r.imageDataPath = o.imageData;
  VgSggReport vg;
  Result<Dataset> ds = input.ends_with(".h5") ? readVgSgg(input, r, &vg) : readDataset(input, r);
  if (!ds) return ds;
  if (input.ends_with(".h5")) {
    std::cerr << input << ": " << vg.imagesRead << " images of the " << o.split << " split (" << vg.imagesOtherSplit
              << " of other splits skipped), " << vg.boxesClamped << " boxes clamped to their image";
    if (!vg.droppedImageIds.empty()) {
      std::cerr << "; image_data.json ids left out as VG-SGG does:";
      for (long long id : vg.droppedImageIds) std::cerr << " " << id;
    }
    std::cerr << "\n";
  }
  if (!o.gqa.empty()) {
    auto tags = readGqaTags(o.gqa);
    if (!tags) return tags.error();
    const size_t n = applyTags(*ds, *tags);
    std::cerr << o.gqa << ": tags for " << n << " of " << ds->images.size() << " images\n";
  }
  return ds;
}

Result<Ontology> loadOntology(const Options& o) {
  if (o.ontology.empty()) return makeError("--ontology is required for this command");
  return Ontology::load(o.ontology);
}

Result<ImageFilter> imageFilter(const Options& o, const Dataset& ds) {
  ImageFilter f;
  for (const std::string& t : o.tags) {
    const size_t eq = t.find('=');
    if (eq == std::string::npos || eq == 0) return makeError("--tag must be NAME=VALUE, got \"" + t + "\"");
    f.tagEquals.emplace_back(t.substr(0, eq), t.substr(eq + 1));
  }
  f.withClasses = o.withClasses;
  f.withoutClasses = o.withoutClasses;
  if (auto s = f.check(ds.classes); !s) return s.error();
  return f;
}

struct Mapping {
  PredicateMap map;
  std::optional<ClassBinding> classes;
};

Result<Mapping> mapping(const Options& o, const Ontology& onto, const Dataset& ds) {
  if (o.predicateMap.empty()) return makeError("--predicate-map is required for this command");
  auto table = readNameMap(o.predicateMap, o.mapName, "predicate_map");
  if (!table) return table.error();
  auto bound = PredicateMap::bind(*table, onto, ds.predicates);
  if (!bound) return bound.error();
  Mapping m{std::move(bound).value(), std::nullopt};
  for (const std::string& w : m.map.warnings) std::cerr << "ogsgg: note: " << w << "\n";
  if (!o.classMap.empty()) {
    auto ct = readNameMap(o.classMap, o.mapName, "class_map");
    if (!ct) return ct.error();
    auto cb = ClassBinding::fromMap(*ct, onto, ds.classes);
    if (!cb) return cb.error();
    m.classes = std::move(cb).value();
  } else {
    m.classes = ClassBinding::byLabel(onto, ds.classes);
  }
  for (const std::string& w : m.classes->warnings) std::cerr << "ogsgg: note: " << w << "\n";
  std::cerr << m.classes->boundCount() << " of " << ds.classes.size() << " source classes match ontology classes\n";
  return m;
}

MappingOptions mappingOptions(const Options& o) {
  MappingOptions m;
  m.ambiguous = o.ambiguous == "first" ? AmbiguousPolicy::First : o.ambiguous == "drop" ? AmbiguousPolicy::Drop : AmbiguousPolicy::All;
  m.enforceConstraints = o.enforce;
  m.semantics = o.semanticsValue();
  return m;
}

Status save(const Dataset& ds, const std::string& path, const std::string& format) {
  return writeDataset(ds, path, format);
}

int runConvert(const Options& o) {
  auto ds = load(o, o.inputs.front());
  if (!ds) return fail(ds.error());
  if (!o.ontology.empty()) {  // the vocabularies (and so a Label Studio config) list the ontology's names too
    auto onto = Ontology::load(o.ontology);
    if (!onto) return fail(onto.error());
    const size_t added = SceneBinding::addOntologyNames(*onto, ds->classes, ds->predicates);
    std::cerr << o.ontology << ": " << added << " of its class and predicate names added to the vocabularies\n";
  }
  if (auto s = save(*ds, o.output, o.to); !s) return fail(s.error());
  std::cerr << "wrote " << o.output << ": " << ds->images.size() << " images\n" << statsTable({{"converted", computeStats(*ds)}});
  return 0;
}

int runFilter(const Options& o) {
  auto ds = load(o, o.inputs.front());
  if (!ds) return fail(ds.error());
  auto filter = imageFilter(o, *ds);
  if (!filter) return fail(filter.error());
  FilterReport imagesReport;
  Dataset out = filterImages(*ds, *filter, &imagesReport);
  FilterReport mapReport;
  if (!o.predicateMap.empty()) {
    auto onto = loadOntology(o);
    if (!onto) return fail(onto.error());
    auto m = mapping(o, *onto, out);
    if (!m) return fail(m.error());
    out = mapPredicates(out, m->map, &*onto, &*m->classes, mappingOptions(o), {o.threads, progressBar("map")}, &mapReport);
    std::cerr << mapReport.tripletsIn << " triplets in, " << mapReport.tripletsOut << " out; " << mapReport.droppedNoTriplets
              << " images left without triplets dropped\n";
  }
  if (auto s = save(out, o.output, o.to); !s) return fail(s.error());
  std::cerr << imagesReport.droppedByTag << " images dropped by tag, " << imagesReport.droppedByClasses << " by classes\n"
            << statsTable({{"input", computeStats(*ds)}, {"filtered", computeStats(out)}});
  return 0;
}

int runAugment(const Options& o) {
  auto ds = load(o, o.inputs.front());
  if (!ds) return fail(ds.error());
  auto onto = loadOntology(o);
  if (!onto) return fail(onto.error());
  Reasoner reasoner(*onto, SceneBinding::bind(*onto, ds->classes, ds->predicates), o.semanticsValue());
  for (const std::string& p : reasoner.binding().problems) std::cerr << "ogsgg: vocabulary: " << p << "\n";
  AugmentReport report;
  const Dataset out = augmentDataset(reasoner, *ds, {o.threads, progressBar("augment")}, &report);
  if (auto s = save(out, o.output, o.to); !s) return fail(s.error());
  std::cerr << report.asserted << " asserted triplets, " << report.added << " added:";
  for (const auto& [rule, n] : report.byRule) std::cerr << " " << rule << " " << n;
  std::cerr << "\n" << statsTable({{"input", computeStats(*ds)}, {"augmented", computeStats(out)}});
  return 0;
}

std::string stem(const std::string& output) { return withoutDatasetExtension(output); }

Status writePair(const StratifiedSplit& split, const std::string& output) {
  const std::string base = stem(output);
  const std::string names = base + "-names.json";
  if (auto s = writeOgsggJson(split.first, base + "-train.json.xz", names); !s) return s;
  return writeOgsggJson(split.second, base + "-val.json.xz", names);
}

int runSplit(const Options& o) {
  auto ds = load(o, o.inputs.front());
  if (!ds) return fail(ds.error());
  if (!(o.ratio >= 0 && o.ratio < 1)) return fail(makeError("--ratio must be in [0, 1)"));
  const StratifiedSplit split = stratifiedSplit(*ds, o.ratio, o.seed);
  if (auto s = writePair(split, o.output); !s) return fail(s.error());
  std::cerr << "wrote " << stem(o.output) << "-train.json.xz and -val.json.xz: " << split.buckets.size() << " buckets\n"
            << statsTable({{"train", computeStats(split.first)}, {"val", computeStats(split.second)}});
  return 0;
}

int runStats(const Options& o) {
  std::vector<std::pair<std::string, DatasetStats>> columns;
  Vocabulary predicates;
  for (const std::string& input : o.inputs) {
    auto ds = load(o, input);
    if (!ds) return fail(ds.error());
    if (columns.empty()) predicates = ds->predicates;
    columns.emplace_back(fs::path(input).filename().string(), computeStats(*ds));
  }
  std::cout << statsTable(columns) << "\n" << predicateTable(predicates, columns);
  return 0;
}

int runPrepare(const Options& o) {
  auto ds = load(o, o.inputs.front());
  if (!ds) return fail(ds.error());
  auto onto = loadOntology(o);
  if (!onto) return fail(onto.error());
  auto m = mapping(o, *onto, *ds);
  if (!m) return fail(m.error());
  PrepareOptions p;
  auto filter = imageFilter(o, *ds);
  if (!filter) return fail(filter.error());
  p.filter = *filter;
  p.mapping = mappingOptions(o);
  p.semantics = o.semanticsValue();
  p.augment = !o.noAugment;
  p.validationRatio = o.ratio;
  p.seed = o.seed;
  p.run = {o.threads, progressBar("prepare")};
  if (auto s = p.check(); !s) return fail(s.error());
  const PrepareResult r = prepareDataset(*ds, *onto, m->map, &*m->classes, p);
  if (auto s = writePair(r.split, o.output); !s) return fail(s.error());
  const std::string name = fs::path(stem(o.output)).filename().string();
  const std::string report = prepareReport(r, *ds, name);
  if (auto s = writeFileAtomic(stem(o.output) + "-report.md", report); !s) return fail(s.error());
  std::cerr << "wrote " << stem(o.output) << "-{train,val}.json.xz, -names.json and -report.md\n";
  std::cout << statsTable({{"Base", r.base}, {"Filter", r.afterFilter}, {"F.+Aug.", r.afterAugment}, {"train", r.train}, {"val", r.validation}});
  return 0;
}

}  // namespace

void addDatasetCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("dataset", commandSummary("dataset"));
  cmd->require_subcommand(1);
  auto reading = [o](CLI::App* sub, bool many) {
    auto* in = sub->add_option("INPUT", o->inputs, "og-sgg JSON (.json/.json.xz), TERESA folder, or VG-SGG.h5")->required();
    if (!many) in->expected(1);
    sub->add_option("--names", o->names, "names file of an og-sgg JSON input (default: beside it)");
    sub->add_option("--split", o->split, "VG-SGG rows, or psg.json images by its test_image_ids, to read: train, test or all")
        ->check(CLI::IsMember({"train", "test", "all"}));
    sub->add_option("--annotator", o->annotator, "Label Studio export with several annotators: whose annotations (completed_by: a user id or email)");
    sub->add_option("--dicts", o->dicts, "VG-SGG-dicts.json (default: beside the h5)");
    sub->add_option("--image-data", o->imageData, "image_data.json (default: beside the h5)");
    sub->add_option("--gqa", o->gqa, "GQA scene graph JSON whose per-image tags (location, ...) to attach");
    sub->add_option("--threads", o->threads, "worker threads (default: every core)");
  };
  auto writing = [o](CLI::App* sub) {
    sub->add_option("-o,--output", o->output, "output dataset")->required();
    std::vector<std::string> writable;
    for (const DatasetFormat* f : datasetFormats())
      if (f->canWrite()) writable.push_back(f->name());
    sub->add_option("--to", o->to, "output format: " + join(writable, ", ") + " (default: by the output path, a folder is teresa, else ogsgg-json)")
        ->check(CLI::IsMember(writable));
  };
  auto mappingOpts = [o](CLI::App* sub, bool required) {
    auto* onto = sub->add_option("--ontology", o->ontology, "OWL ontology");
    auto* map = sub->add_option("--predicate-map", o->predicateMap, "TOML with [<name>.predicate_map] tables (the paper's config.toml)");
    if (required) {
      onto->required();
      map->required();
    }
    sub->add_option("--map-name", o->mapName, "which [<name>.predicate_map] (default: teresa)");
    sub->add_option("--class-map", o->classMap, "TOML with [<name>.class_map]: ontology class = [source classes]");
    sub->add_option("--ambiguous", o->ambiguous, "a source predicate under several ontology predicates, classes undecided: all, first or drop")
        ->check(CLI::IsMember({"all", "first", "drop"}));
    sub->add_flag("--enforce-constraints", o->enforce, "drop triplets whose classes are outside the domain/range tensor C");
    addSemanticsOption(sub, o->semantics);
    sub->add_option("--tag", o->tags, "keep images whose tag has this value, NAME=VALUE (repeatable)");
    sub->add_option("--with-classes", o->withClasses, "keep images with at least one of these classes")->delimiter(',');
    sub->add_option("--without-classes", o->withoutClasses, "drop images with any of these classes")->delimiter(',');
  };

  CLI::App* convert = cmd->add_subcommand("convert", "Read any supported format, write og-sgg JSON or TERESA");
  reading(convert, false);
  writing(convert);
  convert->add_option("--ontology", o->ontology,
                      "also list this ontology's classes and predicates in the written vocabularies (a Label Studio config offers them all)");
  convert->callback([o, &exitCode] { exitCode = runConvert(*o); });

  CLI::App* filter = cmd->add_subcommand("filter", "Ad-hoc image filters, then the predicate map (triplets that map to nothing dropped)");
  reading(filter, false);
  writing(filter);
  mappingOpts(filter, false);
  filter->callback([o, &exitCode] { exitCode = runFilter(*o); });

  CLI::App* augment = cmd->add_subcommand("augment", "Add the triplets the ontology's axioms imply (closure)");
  reading(augment, false);
  writing(augment);
  augment->add_option("--ontology", o->ontology, "OWL ontology")->required();
  addSemanticsOption(augment, o->semantics);
  augment->callback([o, &exitCode] { exitCode = runAugment(*o); });

  CLI::App* split = cmd->add_subcommand("split", "Stratified train/validation split (writes OUT-train.json.xz and OUT-val.json.xz)");
  reading(split, false);
  split->add_option("-o,--output", o->output, "output stem")->required();
  split->add_option("--ratio", o->ratio, "validation share (default 0.1)");
  split->add_option("--seed", o->seed, "random seed (default: the paper's)");
  split->callback([o, &exitCode] { exitCode = runSplit(*o); });

  CLI::App* stats = cmd->add_subcommand("stats", "The paper's Table 2 rows for one or more datasets, and per-predicate counts");
  reading(stats, true);
  stats->callback([o, &exitCode] { exitCode = runStats(*o); });

  CLI::App* prepare = cmd->add_subcommand("prepare", "The whole §3.2 recipe: filter, map, augment, split; with a report");
  reading(prepare, false);
  prepare->add_option("-o,--output", o->output, "output stem NAME: writes NAME-train.json.xz, NAME-val.json.xz, NAME-names.json, NAME-report.md")
      ->required();
  mappingOpts(prepare, true);
  prepare->add_flag("--no-augment", o->noAugment, "skip the augmentation");
  prepare->add_option("--ratio", o->ratio, "validation share (default 0.1)");
  prepare->add_option("--seed", o->seed, "random seed (default: the paper's)");
  prepare->callback([o, &exitCode] { exitCode = runPrepare(*o); });
}

}  // namespace ogsgg::cli

OGSGG_COMMAND_MODULE(ogsgg::cli::addDatasetCommand)
