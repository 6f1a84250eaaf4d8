// The studio's predict path for one image of 15 objects (sample robot image 19) with the embedded
// model: predict + post-process (baseline and OG-SGG) + Graphviz layout + drawing both graphs.
// Goal: under 300 ms.

#include <QApplication>
#include <benchmark/benchmark.h>

#include "core/ontology/ontology.h"
#include "core/scene/formats/dataset_format.h"
#include "core/inspect/image_comparison.h"
#include "core/inspect/loaded_model.h"
#include "widgets/predict/scene_graph_view.h"

namespace {

using namespace ogsgg;

void BM_PredictCompareLayoutDraw(benchmark::State& state) {
  auto onto = Ontology::load(OGSGG_SOURCE_DIR "/ontologies/teresa.owl");
  auto ds = readDataset(OGSGG_SOURCE_DIR "/sample_data/teresa-like/teresa-like.json");
  auto model = LoadedModel::load(OGSGG_SOURCE_DIR "/resources/models/embedded.safetensors", OGSGG_SOURCE_DIR "/resources/vectors/wordnet-250.vec");
  if (!onto || !ds || !model) std::abort();
  const SceneGraph* image = nullptr;
  for (const SceneGraph& g : ds->images)
    if (g.objects.size() == 15) image = &g;
  if (!image) std::abort();
  SceneGraphView baseline, ogsgg;
  baseline.resize(700, 420);
  ogsgg.resize(700, 420);
  for (auto _ : state) {
    auto scores = predictImage(**model, *ds, *image, "");
    const ImageComparison c = compareImage(*onto, *ds, *image, *scores, 16, 1, PostLevel::Axioms);
    baseline.setGraph(layoutSceneGraph(drawingOf(*ds, *image, c.baseline, &c.pruned)));
    ogsgg.setGraph(layoutSceneGraph(drawingOf(*ds, *image, c.ogsgg)));
    benchmark::DoNotOptimize(baseline.grab().size());
    benchmark::DoNotOptimize(ogsgg.grab().size());
  }
  state.SetLabel("15 objects, embedded model, K = 16");
}

BENCHMARK(BM_PredictCompareLayoutDraw)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
