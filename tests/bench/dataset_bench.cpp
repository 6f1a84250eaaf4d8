// Dataset pipeline benchmarks on a VG-SGG-shaped dataset (62,723 images): the in-memory §3.2
// recipe (map + filter + augment + stats, TERESA map, teresa.owl) on one core and on all; og-sgg
// JSON parse and write; xz on top. Goals: recipe < 1 s on one core; JSON parse >= 100 MB/s.

#include <sys/resource.h>

#include <benchmark/benchmark.h>

#include "core/pipeline/prepare.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/util/xz.h"
#include "tests/bench/vg_like.h"

namespace {

using namespace ogsgg;

constexpr size_t kImages = 62723;

const Dataset& vg() {
  static const Dataset ds = bench::vgLikeDataset(kImages, 11);
  return ds;
}

const Ontology& teresa() {
  static const Ontology onto = [] {
    auto o = Ontology::load(OGSGG_SOURCE_DIR "/ontologies/teresa.owl");
    if (!o) std::abort();
    return std::move(o).value();
  }();
  return onto;
}

const PredicateMap& teresaMap() {
  static const PredicateMap map = [] {
    auto table = readNameMap(OGSGG_SOURCE_DIR "/tests/data/scenes/teresa-map.toml", "teresa", "predicate_map");
    if (!table) std::abort();
    auto m = PredicateMap::bind(*table, teresa(), vg().predicates);
    if (!m) std::abort();
    return std::move(m).value();
  }();
  return map;
}

double peakMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

void BM_Recipe(benchmark::State& state) {
  const Dataset& ds = vg();
  const ClassBinding classes = ClassBinding::byLabel(teresa(), ds.classes);
  RunOptions run{static_cast<int>(state.range(0)), {}};
  size_t kept = 0, added = 0;
  for (auto _ : state) {
    FilterReport fr;
    const Dataset filtered = mapPredicates(ds, teresaMap(), &teresa(), &classes, {}, run, &fr);
    Reasoner reasoner(teresa(), SceneBinding::bind(teresa(), filtered.classes, filtered.predicates));
    AugmentReport ar;
    const Dataset augmented = augmentDataset(reasoner, filtered, run, &ar);
    const DatasetStats base = computeStats(ds), after = computeStats(augmented);
    benchmark::DoNotOptimize(base.triplets + after.triplets);
    kept = filtered.images.size();
    added = ar.added;
  }
  state.counters["images_in"] = static_cast<double>(ds.images.size());
  state.counters["images_kept"] = static_cast<double>(kept);
  state.counters["triplets_added"] = static_cast<double>(added);
  state.counters["peak_MiB"] = peakMiB();
}

void BM_JsonWrite(benchmark::State& state) {
  std::string text;
  for (auto _ : state) {
    text = writeOgsggJsonImages(vg());
    benchmark::DoNotOptimize(text.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.counters["MB"] = static_cast<double>(text.size()) / 1e6;
}

void BM_JsonParse(benchmark::State& state) {
  const std::string text = writeOgsggJsonImages(vg());
  const std::string names = writeOgsggJsonNames(vg());
  for (auto _ : state) {
    auto ds = parseOgsggJson(text, names, "vg.json", "vg-names.json");
    if (!ds) state.SkipWithError(ds.error().what().c_str());
    benchmark::DoNotOptimize(ds->images.size());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.counters["peak_MiB"] = peakMiB();
}

void BM_XzCompress(benchmark::State& state) {
  const std::string text = writeOgsggJsonImages(vg());
  size_t packed = 0;
  for (auto _ : state) {
    auto xz = compressXz(text, static_cast<int>(state.range(0)));
    packed = xz->size();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
  state.counters["ratio"] = static_cast<double>(text.size()) / static_cast<double>(packed);
}

void BM_XzDecompress(benchmark::State& state) {
  const std::string text = writeOgsggJsonImages(vg());
  const std::string packed = *compressXz(text);
  for (auto _ : state) {
    auto plain = decompressXz(packed);
    benchmark::DoNotOptimize(plain->size());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * text.size()));
}

BENCHMARK(BM_Recipe)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_JsonWrite)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_JsonParse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_XzCompress)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(1)->UseRealTime();
BENCHMARK(BM_XzDecompress)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
