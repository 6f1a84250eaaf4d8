// Object proposals through OpenCV dnn: a Darknet YOLO of ~11 MB (random weights, written here: a
// YOLOv3-tiny-like backbone, 416 × 416 input, 80 classes) over the 25 sample robot images (640 × 480),
// reading, letterboxing, the forward pass, decoding and NMS included. Every one of the 507 cells proposes
// a box above the 0.25 threshold, so NMS works hard (an upper bound on decoding). Reports images per second.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "core/detect/detect_images.h"
#include "core/detect/dnn_detector.h"
#include "core/detect/yolo_decoder.h"
#include "tests/support/darknet_writer.h"

namespace ogsgg {
namespace {

namespace fs = std::filesystem;

void DetectSampleImages(benchmark::State& state) {
  const std::string dir = (fs::temp_directory_path() / "ogsgg-bench-detect").string();
  fs::create_directories(dir);
  test::writeDarknetBackbone(dir, 80);
  DetectorOptions o;
  o.model = dir + "/bench.cfg";
  o.weights = dir + "/bench.weights";
  o.names = dir + "/bench.names";
  auto detector = DnnDetector::load(o);
  if (!detector) {
    state.SkipWithError(detector.error().what().c_str());
    return;
  }
  auto files = imageFilesIn(OGSGG_SOURCE_DIR "/sample_data/teresa-like/images");
  if (!files) {
    state.SkipWithError(files.error().what().c_str());
    return;
  }
  const DetectorLabels labels = DetectorLabels::identity((*detector)->classNames());
  size_t boxes = 0;
  for (auto _ : state) {
    auto ds = detectImages(**detector, labels, *files, Unmapped::Drop);
    if (!ds) {
      state.SkipWithError(ds.error().what().c_str());
      return;
    }
    for (const SceneGraph& g : ds->images) boxes += g.objects.size();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * files->size()));
  state.counters["weights_MB"] = static_cast<double>(fs::file_size(o.weights)) / 1e6;
  state.counters["boxes_per_image"] = static_cast<double>(boxes) / static_cast<double>(state.iterations() * files->size());
}
BENCHMARK(DetectSampleImages)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3);

// Class-wise NMS of N candidates on a grid (none overlaps: the worst case, every one survives), kept at 300,
// as a 8192 × 8192 input's hundreds of thousands of candidates are.
void SuppressCandidates(benchmark::State& state) {
  std::vector<Detection> crowd;
  const int n = static_cast<int>(state.range(0));
  for (int i = 0; i < n; ++i)
    crowd.push_back({i % 80, 0.3f + 0.5f * static_cast<float>(i % 1000) / 1000, {static_cast<double>((i % 1000) * 18), static_cast<double>((i / 1000) * 18), 16, 16}});
  for (auto _ : state) benchmark::DoNotOptimize(suppressPerClass(crowd, 0.45f, 300));
  state.SetItemsProcessed(state.iterations() * n);
}
BENCHMARK(SuppressCandidates)->Arg(2000)->Arg(200000)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace ogsgg

BENCHMARK_MAIN();
