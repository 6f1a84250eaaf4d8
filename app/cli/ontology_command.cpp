#include "app/cli/ontology_command.h"

#include "app/cli/command_error.h"
#include "app/cli/semantics_option.h"
#include "app/cli/command_list.h"
#include "app/cli/command_module.h"

#include <cstring>
#include <iostream>
#include <memory>

#include "core/curate/axiom_suggestions.h"
#include "core/ontology/constraint_export.h"
#include "core/ontology/constraint_tensor.h"
#include "core/ontology/dataset_reasoning.h"
#include "core/ontology/ontology_report.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/util/atomic_file.h"
#include "core/util/buffered_output.h"
#include "core/util/text.h"

namespace ogsgg::cli {
namespace {

struct Options {
  std::string file;
  std::string base;
  std::string syntax = "auto";
  std::string classes = "all";
  std::string output;
  std::string scene;
  std::string names;
  bool reflexive = false;
  bool explain = false;
  bool packBits = false;
  std::string imports = "follow";
  std::vector<std::string> importPaths;
  bool strictImports = false;
  std::string semantics = "restrictions";
  SuggestOptions suggest;
  Semantics semanticsValue() const { return semantics == "paper" ? Semantics::Paper : Semantics::Restrictions; }  // CLI11 checked the name
};

Result<Ontology> loadOntology(const Options& o) {
  OntologyLoadOptions options;
  options.rdf.baseIri = o.base;
  if (o.syntax == "rdfxml") options.rdf.syntax = RdfSyntax::RdfXml;
  else if (o.syntax == "turtle") options.rdf.syntax = RdfSyntax::Turtle;
  else if (o.syntax == "ntriples") options.rdf.syntax = RdfSyntax::NTriples;
  options.imports = o.imports == "none" ? ImportMode::None : ImportMode::Follow;
  options.importPaths = o.importPaths;
  options.strictImports = o.strictImports;
  return Ontology::load(o.file, options);
}

Result<ClassSelection> classSelection(const std::string& spec) {
  if (spec == "all") return ClassSelection::all();
  if (spec == "all-loaded") return ClassSelection::allLoaded();
  if (spec == "leaves") return ClassSelection::leaves();
  std::string text;
  if (!readTextFile(spec, text))
    return makeFileError(spec, "--classes must be all, all-loaded, leaves or a file of class names (one a line); this one " + readProblem(spec));
  std::vector<std::string> names = nameLines(text);
  if (names.empty()) return makeFileError(spec, "holds no class names");
  return ClassSelection::byNames(std::move(names));
}

Result<Dataset> loadScene(const Options& o) {
  return readOgsggJson(o.scene, o.names.empty() ? defaultNamesPath(o.scene) : o.names);
}

int runInfo(const Options& o) {
  auto onto = loadOntology(o);
  if (!onto) return fail(onto.error());
  std::cout << ontologyInfoText(*onto);
  return 0;
}

int runConstraints(const Options& o) {
  auto onto = loadOntology(o);
  if (!onto) return fail(onto.error());
  auto selection = classSelection(o.classes);
  if (!selection) return fail(selection.error());
  auto tensor = ConstraintTensor::build(*onto, *selection, o.semanticsValue());
  if (!tensor) {
    Error e = tensor.error();
    if (e.file.empty() && selection->kind == ClassSelection::Kind::Names) e.file = o.classes;  // the names came from this file
    return fail(e);
  }
  const NpyLayout layout = o.packBits ? NpyLayout::PackedBits : NpyLayout::Bool;
  if (o.packBits && !o.output.ends_with(".npy") && !o.output.ends_with(".npy.xz"))
    return fail(makeError("--packbits applies to .npy output; give -o OUT.npy"));
  if (o.output.empty()) {
    auto out = BufferedOutput::toStdout();
    writeConstraintsJson(*onto, *tensor, *out);
    if (auto s = out->finish(); !s) return fail(s.error());
    return 0;
  }
  if (!o.output.ends_with(".json")) {
    // A dense file of every cell: say its size before a long write (60,000 classes x 10 predicates are 36 GB).
    const uint64_t cells = tensor->cellCount(), bytes = o.packBits ? cells / std::max(1, tensor->predicateCount()) * ((tensor->predicateCount() + 7) / 8) : cells;
    if (bytes >= (uint64_t{1} << 30))
      std::cerr << "ogsgg: writing " << bytes / (1 << 20) << " MiB of cells" << (o.output.ends_with(".xz") ? " (before compression)" : "")
                << (o.packBits ? "" : "; --packbits writes an eighth of that") << ", and a .json output lists only the " << tensor->countAllowed()
                << " allowed cells\n";
  }
  if (auto s = writeConstraints(*onto, *tensor, o.output, layout); !s) return fail(s.error());
  std::cerr << "wrote " << o.output << ": " << tensor->classCount() << " classes x " << tensor->classCount() << " x "
            << tensor->predicateCount() << " predicates, " << tensor->countAllowed() << " allowed cells"
            << (o.packBits ? " (bits packed along the predicate axis, as np.packbits(C, axis=-1))" : "") << "\n";
  return 0;
}

int runCheck(const Options& o) {
  auto onto = loadOntology(o);
  if (!onto) return fail(onto.error());
  auto scene = loadScene(o);
  if (!scene) return fail(scene.error());
  Reasoner reasoner(*onto, SceneBinding::bind(*onto, scene->classes, scene->predicates), o.semanticsValue());
  std::cout << violationsText(checkDataset(reasoner, *scene), reasoner.binding());
  return 0;
}

int runClosure(const Options& o) {
  auto onto = loadOntology(o);
  if (!onto) return fail(onto.error());
  auto scene = loadScene(o);
  if (!scene) return fail(scene.error());
  Reasoner reasoner(*onto, SceneBinding::bind(*onto, scene->classes, scene->predicates), o.semanticsValue());
  for (const std::string& p : reasoner.binding().problems) std::cerr << "ogsgg: vocabulary: " << p << "\n";
  ClosureOptions options;
  options.reflexiveLoops = o.reflexive;
  ClosureStats stats;
  std::string explained;
  const Dataset closed = closeDataset(reasoner, *scene, options, &stats, o.explain ? &explained : nullptr);
  std::cerr << explained;
  if (o.output.empty()) {
    auto out = BufferedOutput::toStdout();
    writeOgsggJsonImages(closed, *out);
    if (auto s = out->finish(); !s) return fail(s.error());
  } else {
    const std::string names = namesPathFor(o.output);
    if (auto s = writeOgsggJson(closed, o.output, names); !s) return fail(s.error());
    std::cerr << "wrote " << o.output << " and " << names << "\n";
  }
  std::cerr << stats.asserted << " asserted triplets, " << stats.implied << " implied added";
  for (const auto& [rule, n] : stats.byRule) std::cerr << (rule == stats.byRule.begin()->first ? ": " : ", ") << rule << " " << n;
  std::cerr << "\n";
  return 0;
}

int runSuggest(Options o) {
  auto onto = loadOntology(o);
  if (!onto) return fail(onto.error());
  auto ds = loadScene(o);
  if (!ds) return fail(ds.error());
  o.suggest.semantics = o.semanticsValue();
  std::vector<AxiomProposal> proposals = suggestAxiomChanges(*ds, *onto, o.suggest);
  RdfParseOptions rdf;
  rdf.baseIri = o.base;
  auto graph = RdfGraph::parseFile(o.file, rdf);
  if (!graph) return fail(graph.error());
  if (auto s = measureEffects(proposals, *graph, *onto, *ds, o.suggest.semantics); !s) return fail(s.error());
  const std::string md = proposalsMarkdown(proposals, *onto);
  if (!o.output.empty()) {
    const std::string text = o.output.ends_with(".ttl") ? turtlePatch(proposals, *onto)
                             : o.output.ends_with(".rq") ? sparqlUpdate(proposals, *onto)
                             : o.output.ends_with(".md") ? md
                                                          : std::string();
    if (text.empty()) return fail(makeFileError(o.output, "is not a .ttl (Turtle patch), .rq (SPARQL Update) or .md name"));
    if (auto s = writeFileAtomic(o.output, text); !s) return fail(s.error());
  }
  std::cout << md << std::flush;
  std::cerr << proposals.size() << " changes proposed" << (o.output.empty() ? "" : ", written to " + o.output) << "\n";
  return 0;
}

}  // namespace

void addOntologyCommand(CLI::App& app, int& exitCode) {
  auto opts = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("ontology", commandSummary("ontology"));
  cmd->require_subcommand(1);
  auto common = [opts](CLI::App* sub) {
    sub->add_option("FILE", opts->file, "OWL ontology (RDF/XML, Turtle or N-Triples)")->required();
    sub->add_option("--base", opts->base, "Base IRI for relative IRIs (default: the file's file:// IRI)");
    sub->add_option("--syntax", opts->syntax, "auto, rdfxml, turtle or ntriples")
        ->check(CLI::IsMember({"auto", "rdfxml", "turtle", "ntriples"}));
    sub->add_option("--imports", opts->imports, "follow owl:imports (offline) or none: the file alone")
        ->check(CLI::IsMember({"follow", "none"}));
    sub->add_option("--import-path", opts->importPaths, "folder searched for imported ontologies (repeatable; also $OGSGG_IMPORT_PATH)");
    sub->add_flag("--strict-imports", opts->strictImports, "an import that cannot be resolved is an error, not a warning");
  };
  CLI::App* info = cmd->add_subcommand("info", "Classes, predicates with their axioms, and unsupported constructs");
  common(info);
  info->callback([opts, &exitCode] { exitCode = runInfo(*opts); });

  CLI::App* constraints = cmd->add_subcommand("constraints", "Write the domain/range tensor C (OG-SGG §3.3)");
  common(constraints);
  constraints->add_option("--classes", opts->classes,
                          "all (the main file's classes), all-loaded (with imported ones), leaves, or a file of class names (one a line)");
  constraints->add_option("-o,--output", opts->output, "OUT.json, OUT.npy or OUT.npy.xz (default: JSON on stdout)");
  constraints->add_flag("--packbits", opts->packBits,
                        ".npy as uint8 [classes, classes, ceil(P/8)], bits packed along the predicate axis like np.packbits(C, axis=-1); "
                        "np.unpackbits(a, axis=-1, count=P) restores the paper's bool array");
  addSemanticsOption(constraints, opts->semantics);
  constraints->callback([opts, &exitCode] { exitCode = runConstraints(*opts); });

  CLI::App* suggest = cmd->add_subcommand("suggest", "Axiom changes an annotated dataset asks for (widen a domain or range, drop a characteristic), as a patch");
  common(suggest);
  // og-sgg JSON, as `ontology check` reads: the module stays without the other formats' libraries (HDF5).
  suggest->add_option("--dataset", opts->scene, "the annotated og-sgg JSON dataset (.json or .json.xz)")->required();
  suggest->add_option("--names", opts->names, "names file (default: beside the dataset)");
  suggest->add_option("-o,--output", opts->output, "patch.ttl (Turtle # remove / # add), patch.rq (SPARQL Update) or summary.md");
  suggest->add_option("--min-support", opts->suggest.minSupport, "evidence triplets a change needs (default 3)");
  suggest->add_option("--min-confidence", opts->suggest.minConfidence,
                      "share of the property's annotated triplets that are evidence (default 0.1)")->check(CLI::Range(0.0, 1.0));
  addSemanticsOption(suggest, opts->semantics);
  suggest->callback([opts, &exitCode] { exitCode = runSuggest(*opts); });

  for (const char* name : {"check", "closure"}) {
    const bool isCheck = std::string(name) == "check";
    CLI::App* sub = cmd->add_subcommand(name, isCheck ? "List the axiom violations of each image of an og-sgg JSON dataset"
                                                      : "Add every implied triplet to each image (OG-SGG §3.2 augmentation)");
    common(sub);
    sub->add_option("SCENE", opts->scene, "og-sgg JSON dataset (.json or .json.xz)")->required();
    sub->add_option("--names", opts->names, "names file (default: <SCENE stem>-names.json or names.json beside it)");
    addSemanticsOption(sub, opts->semantics);
    if (isCheck) {
      sub->callback([opts, &exitCode] { exitCode = runCheck(*opts); });
    } else {
      sub->add_option("-o,--output", opts->output, "write the augmented dataset here (and its names file beside it)");
      sub->add_flag("--reflexive-loops", opts->reflexive, "emit p(a,a) for reflexive predicates when implied");
      sub->add_flag("--explain", opts->explain, "list each implied triplet with the rule that gave it and the fact it came from (on stderr)");
      sub->callback([opts, &exitCode] { exitCode = runClosure(*opts); });
    }
  }
}

}  // namespace ogsgg::cli

OGSGG_COMMAND_MODULE(ogsgg::cli::addOntologyCommand)
