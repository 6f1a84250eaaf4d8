// Post-processing + metrics for 10,000 images of 12 objects and 8 predicates (teresa.owl), each level,
// k = 1 and k = P, K = 20/50/100, on one core. Goal: under 0.5 s in total.

#include <random>

#include <benchmark/benchmark.h>

#include "core/eval/evaluation.h"

namespace {

using namespace ogsgg;

struct Bench {
  std::unique_ptr<Ontology> onto;
  Dataset test;
  ScoreSet scores;
  SceneBinding binding;
};

const Bench& bench() {
  static const Bench b = [] {
    Bench b;
    auto o = Ontology::load(OGSGG_SOURCE_DIR "/ontologies/teresa.owl");
    if (!o) std::abort();
    b.onto = std::make_unique<Ontology>(std::move(o).value());
    b.test.classes = Vocabulary({"person", "chair", "table", "cup", "window", "plant", "door", "pen", "paper", "counter"});
    b.test.predicates = Vocabulary({"on top of", "below", "behind", "in front of", "next to", "holding", "sitting at", "sitting on"});
    b.binding = SceneBinding::bind(*b.onto, b.test.classes, b.test.predicates);
    std::mt19937 rng(5);
    std::uniform_int_distribution<int> cls(0, 9), obj(0, 11), pred(0, 7);
    std::normal_distribution<float> score(0, 1);
    for (int i = 0; i < 10000; ++i) {
      SceneGraph g;
      g.id = std::to_string(i);
      for (int k = 0; k < 12; ++k) g.objects.push_back({cls(rng), {}});
      for (int k = 0; k < 20; ++k) {
        const int s = obj(rng), o2 = obj(rng);
        if (s != o2) g.addTriplet({s, pred(rng), o2});
      }
      ScoreTable t(12, 8);
      for (float& v : t.data()) v = score(rng);
      b.scores.images[g.id] = std::move(t);
      b.test.images.push_back(std::move(g));
    }
    return b;
  }();
  return b;
}

void BM_PostAndMetrics(benchmark::State& state) {
  const Bench& b = bench();
  const PostLevel level = static_cast<PostLevel>(state.range(0));
  EvaluationOptions o;
  o.levels = {level};
  o.run.threads = 1;
  for (auto _ : state) {
    EvaluationReport report;
    if (!evaluate(b.test, b.scores, *b.onto, b.binding, nullptr, o, "bench", report)) std::abort();
    benchmark::DoNotOptimize(report.rows[0].values[1][20].recall);
  }
  state.counters["us_per_image"] =
      benchmark::Counter(static_cast<double>(b.test.images.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetLabel(postLevelName(level));
}

void BM_AllLevels(benchmark::State& state) {
  const Bench& b = bench();
  EvaluationOptions o;
  o.run.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    EvaluationReport report;
    if (!evaluate(b.test, b.scores, *b.onto, b.binding, nullptr, o, "bench", report)) std::abort();
    benchmark::DoNotOptimize(report.rows.size());
  }
}

BENCHMARK(BM_PostAndMetrics)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_AllLevels)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
