// The review queue and "which image next" at the sizes issue 31 names: review of 1,000 synthetic robot images (with
// the embedded model's scores computed in the benchmark, and from scores already made), and the ranking of a
// 10,000-image pool from its scores. Goals: review under 1 s, ranking under 2 s (whole processes: see the note).
// Agreement and merge of 10,000 images × 3 annotators with independent noise (goal for `ogsgg agree`, whole
// process: under 2 s).

#include <random>

#include <benchmark/benchmark.h>

#include "core/curate/acquisition.h"
#include "core/curate/agreement.h"
#include "core/curate/annotation_noise.h"
#include "core/curate/review.h"
#include "core/inspect/loaded_model.h"
#include "core/model/model_scores.h"
#include "core/synth/scene_generator.h"

namespace {

using namespace ogsgg;

struct Bench {
  std::unique_ptr<Ontology> onto;
  std::shared_ptr<const LoadedModel> model;
  Dataset review, pool, annotated;
  std::vector<AnnotatorDataset> annotators;
  ScoreSet reviewScores, poolScores;
};

const Bench& bench() {
  static const Bench b = [] {
    Bench b;
    auto o = Ontology::load(OGSGG_SOURCE_DIR "/ontologies/teresa.owl");
    auto m = LoadedModel::load(OGSGG_SOURCE_DIR "/resources/models/embedded.safetensors", OGSGG_SOURCE_DIR "/resources/vectors/wordnet-250.vec");
    if (!o || !m) std::abort();
    b.onto = std::make_unique<Ontology>(std::move(o).value());
    b.model = *m;
    b.review = synth::SceneGenerator(synth::Profile::TeresaLike, 41).dataset(1000);
    b.pool = synth::SceneGenerator(synth::Profile::TeresaLike, 42).dataset(10000);
    b.annotated = synth::SceneGenerator(synth::Profile::TeresaLike, 43).dataset(500);
    const Dataset clean = synth::SceneGenerator(synth::Profile::TeresaLike, 21).dataset(10000);
    for (unsigned seed : {1u, 2u, 3u}) {
      Dataset d = clean;
      injectNoise(d, *b.onto, {0.05, 0.03, 0.10, 0.01}, seed);
      b.annotators.push_back({std::string(1, static_cast<char>('A' + seed - 1)), std::move(d)});
    }
    auto s = predictDataset(*b.model->model, b.review, *b.model->vectors);
    if (!s || !fitScores(*s, b.review, "embedded", {MissingColumn::NaN, true})) std::abort();
    b.reviewScores = std::move(s).value();
    // The pool's scores: made up (the ranking reads only their values), as the model's shape.
    std::mt19937 rng(7);
    std::normal_distribution<float> score(0, 2);
    b.poolScores.predicates = b.pool.predicates.names();
    for (const SceneGraph& g : b.pool.images) {
      const int n = static_cast<int>(g.objects.size());
      if (n < 2) continue;
      ScoreTable t(n, b.pool.predicates.size());
      for (float& v : t.data()) v = score(rng);
      b.poolScores.images[g.id] = std::move(t);
    }
    return b;
  }();
  return b;
}

void BM_PredictAndReview1000(benchmark::State& state) {
  const Bench& b = bench();
  for (auto _ : state) {
    auto s = predictDataset(*b.model->model, b.review, *b.model->vectors);
    if (!s || !fitScores(*s, b.review, "embedded", {MissingColumn::NaN, true})) std::abort();
    auto r = reviewDataset(b.review, *b.onto, &*s, nullptr);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_PredictAndReview1000)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Review1000FromScores(benchmark::State& state) {
  const Bench& b = bench();
  for (auto _ : state) {
    auto r = reviewDataset(b.review, *b.onto, &b.reviewScores, nullptr);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Review1000FromScores)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Rank10000FromScores(benchmark::State& state) {
  const Bench& b = bench();
  for (auto _ : state) {
    auto r = rankPool(b.pool, b.poolScores, b.annotated, *b.onto);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Rank10000FromScores)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Agree10000x3(benchmark::State& state) {
  const Bench& b = bench();
  for (auto _ : state) {
    auto r = measureAgreement(b.annotators, *b.onto);
    if (!r) std::abort();
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Agree10000x3)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_MergeMajority10000x3(benchmark::State& state) {
  const Bench& b = bench();
  for (auto _ : state) {
    auto r = mergeAnnotations(b.annotators, *b.onto, MergePolicy::Majority);
    if (!r) std::abort();
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_MergeMajority10000x3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
