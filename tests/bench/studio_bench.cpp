// The studio's predict path for one image of 15 objects (sample robot image 19) with the embedded
// model: predict + post-process (baseline and OG-SGG) + Graphviz layout + drawing both graphs.
// Goal: under 300 ms. And the UI thread's longest pause while three models load, a detector proposes
// boxes for the 25 sample images and the network suggests triplets (goal: under 50 ms).

#include <functional>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QMessageBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <benchmark/benchmark.h>

#include "tests/support/darknet_writer.h"
#include "widgets/assist/assist_controller.h"
#include "widgets/predict/predict_panel.h"
#include "widgets/predict/prediction_runner.h"
#include "widgets/shell/main_window.h"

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

// Waits (the event loop running) until `done`; false after `ms`.
bool waitFor(const std::function<bool()>& done, int ms) {
  QElapsedTimer t;
  t.start();
  while (!done()) {
    if (t.elapsed() > ms) return false;
    QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
  }
  return true;
}

void BM_UiGapWhileModelsLoad(benchmark::State& state) {
  QTemporaryDir tmp, nets;
  // An 11 MB YOLOv3-tiny-like detector of 80 classes (objectness logit 0: about 29 proposals an image).
  test::writeDarknetBackbone(nets.path().toStdString(), 80, 0.0f);
  const QString from = QStringLiteral(OGSGG_SOURCE_DIR "/sample_data/teresa-like"), to = tmp.filePath(QStringLiteral("teresa-like"));
  QDir().mkpath(to + QStringLiteral("/images"));
  for (const char* f : {"teresa-like.json", "teresa-like-names.json"})
    QFile::copy(from + QLatin1Char('/') + QLatin1String(f), to + QLatin1Char('/') + QLatin1String(f));
  for (const QString& image : QDir(from + QStringLiteral("/images")).entryList(QDir::Files))
    QFile::copy(from + QStringLiteral("/images/") + image, to + QStringLiteral("/images/") + image);
  const QString model = QStringLiteral(OGSGG_SOURCE_DIR "/resources/models/embedded.safetensors");
  double longestMs = 0;
  for (auto _ : state) {
    MainWindow w;
    w.setCloseAnswer([] { return int(QMessageBox::Discard); });
    w.predictPanel()->runner()->setDefaultModel(model, QStringLiteral(OGSGG_SOURCE_DIR "/resources/vectors/wordnet-250.vec"));
    if (!w.openProject({QStringLiteral(OGSGG_SOURCE_DIR "/ontologies/teresa.owl"), to + QStringLiteral("/teresa-like.json"), {}})) std::abort();
    w.show();
    waitFor([] { return false; }, 200);  // the first paint is not what this measures
    QElapsedTimer clock;
    qint64 last = 0, longest = 0;
    QTimer tick;
    QObject::connect(&tick, &QTimer::timeout, [&] {
      const qint64 now = clock.nsecsElapsed();
      longest = std::max(longest, now - last);
      last = now;
    });
    int detectorReady = 0, finished = 0, modelLoaded = 0;
    QObject::connect(w.assist(), &AssistController::detectorLoaded, [&] { ++detectorReady; });
    QObject::connect(w.assist(), &AssistController::detectionFinished, [&] { ++finished; });
    QObject::connect(w.predictPanel()->runner(), &PredictionRunner::modelLoaded, [&] { ++modelLoaded; });
    clock.start();
    tick.start(5);
    w.assist()->loadDetector(nets.filePath(QStringLiteral("bench.cfg")), nets.filePath(QStringLiteral("bench.weights")),
                             nets.filePath(QStringLiteral("bench.names")), {}, {});
    if (!waitFor([&] { return detectorReady == 1; }, 60000)) std::abort();
    w.assist()->detectAll();
    w.assist()->suggest();
    w.predictPanel()->runner()->loadModel(model);
    if (!waitFor([&] { return finished == 1 && !w.assist()->isSuggesting() && modelLoaded == 1; }, 120000)) std::abort();
    tick.stop();
    longestMs = std::max(longestMs, static_cast<double>(longest) / 1e6);
  }
  state.counters["longest_gap_ms"] = longestMs;
  state.SetLabel("3 model loads, 25 images detected, suggestions: the UI thread's longest pause");
}

BENCHMARK(BM_UiGapWhileModelsLoad)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace

int main(int argc, char** argv) {
  qputenv("QT_QPA_PLATFORM", "offscreen");
  QStandardPaths::setTestModeEnabled(true);  // no user's settings or recent projects
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
