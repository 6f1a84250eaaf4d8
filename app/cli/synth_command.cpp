#include "app/cli/synth_command.h"

#include "app/cli/command_error.h"
#include "app/cli/command_list.h"
#include "app/cli/command_module.h"

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>

#include "app/cli/progress_bar.h"
#include "core/curate/annotation_noise.h"
#include "core/pipeline/dataset_stats.h"
#include "core/util/atomic_file.h"
#include "core/util/module_path.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/scene/formats/teresa_format.h"
#include "core/synth/renderer.h"

namespace ogsgg::cli {
namespace {

struct Options {
  std::string profile = "teresa-like";
  size_t images = 25;
  unsigned seed = 1;
  std::string out;
  bool render = false, boxes = false;
  int threads = 0;
  std::string noise, manifest, ontology;
};

int run(const Options& o) {
  namespace fs = std::filesystem;
  const auto start = std::chrono::steady_clock::now();
  const synth::Profile profile = synth::parseProfile(o.profile).value_or(synth::Profile::TeresaLike);  // CLI11 checked the name
  const synth::SceneGenerator gen(profile, o.seed);
  std::error_code ec;
  fs::create_directories(o.out, ec);
  if (ec) {
    std::cerr << "ogsgg: " << o.out << ": cannot create the folder: " << ec.message() << "\n";
    return 1;
  }
  std::optional<NoiseRates> rates;
  std::optional<Ontology> onto;
  if (!o.noise.empty()) {  // known errors, for scoring a review (`ogsgg review --manifest`)
    auto parsed = parseNoiseRates(o.noise);
    if (!parsed) return fail(parsed.error());
    rates = *parsed;
    if (o.manifest.empty()) return fail(makeError("--noise needs --noise-manifest M.json: the list of the errors put in"));
    if (o.ontology.empty() && profile != synth::Profile::TeresaLike)
      return fail(makeError("--noise on " + std::string(synth::profileName(profile)) + ": give --ontology, the one its errors must respect"));
    auto loaded = Ontology::load(o.ontology.empty() ? dataPath("ontologies/teresa.owl") : o.ontology);
    if (!loaded) return fail(loaded.error());
    onto = std::move(loaded).value();
  } else if (!o.manifest.empty()) {
    return fail(makeError("--noise-manifest without --noise: give the error rates, e.g. --noise wrong=0.05,reversed=0.03"));
  }
  const RunOptions run{o.threads, progressBar("synth")};
  Dataset ds = gen.dataset(o.images, run);
  if (rates) {
    const NoiseManifest manifest = injectNoise(ds, *onto, *rates, o.seed);
    if (auto s = writeFileAtomic(o.manifest, manifestJson(manifest, ds)); !s) return fail(s.error());
    std::cerr << "noise: " << manifest.count(InjectedError::Kind::WrongPredicate) << " wrong predicates, " << manifest.count(InjectedError::Kind::Reversed)
              << " reversed, " << manifest.count(InjectedError::Kind::Missing) << " dropped, " << manifest.count(InjectedError::Kind::DuplicateBox)
              << " duplicate boxes; listed in " << o.manifest << "\n";
  }
  const std::string stem = (fs::path(o.out) / synth::profileName(profile)).string();
  if (auto s = writeOgsggJson(ds, stem + ".json", stem + "-names.json"); !s) return fail(s.error());
  if (profile == synth::Profile::TeresaLike)
    if (auto s = TeresaFormat().write(ds, (fs::path(o.out) / "teresa").string()); !s) {
      std::cerr << "ogsgg: " << s.error().what() << "\n";
      return 1;
    }
  if (o.render)
    if (auto s = synth::writePngs(gen, o.images, (fs::path(o.out) / "images").string(), {o.threads, progressBar("render")}, o.boxes); !s)
      return fail(s.error());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cerr << "wrote " << o.images << " " << synth::profileName(profile) << " images to " << o.out << " in " << secs << " s\n";
  std::cout << statsTable({{synth::profileName(profile), computeStats(ds)}});
  return 0;
}

}  // namespace

void addSynthCommand(CLI::App& app, int& exitCode) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("synth", commandSummary("synth"));
  cmd->add_option("--profile", o->profile,
                  "vg-like (a source shaped like VG-SGG: 150 classes, its 50 predicates and long tail), vg-like-clean (the earlier "
                  "source: every predicate an alias of a robot relation) or teresa-like (robot test set)")
      ->check(CLI::IsMember({"vg-like", "vg-like-clean", "teresa-like"}));
  cmd->add_option("--images", o->images, "number of images");
  cmd->add_option("--seed", o->seed, "seed: the same seed gives the same files");
  cmd->add_option("--out", o->out, "output folder: <profile>.json + names (and teresa/ for the robot profile)")->required();
  cmd->add_flag("--render", o->render, "also draw images/<id>.png");
  cmd->add_flag("--boxes", o->boxes, "draw the annotated boxes and labels on the images");
  cmd->add_option("--noise", o->noise,
                  "give the annotation known errors: wrong=R,reversed=R,missing=R,duplicate=R (rates; a wrong predicate is one the ontology "
                  "allows for the pair, a reversal only where the reversed triplet is allowed)");
  cmd->add_option("--noise-manifest", o->manifest, "with --noise: write every error put in to this JSON (for ogsgg review --manifest)");
  cmd->add_option("--ontology", o->ontology, "with --noise: the ontology (default: the profile's, ontologies/teresa.owl for teresa-like)");
  cmd->add_option("--threads", o->threads, "worker threads (default: every core)");
  cmd->callback([o, &exitCode] { exitCode = run(*o); });
}

}  // namespace ogsgg::cli

OGSGG_COMMAND_MODULE(ogsgg::cli::addSynthCommand)
