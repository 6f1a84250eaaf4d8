// Scene graph network inference, one image of 10 objects (90 pairs): the Eigen engine vs LibTorch on
// the same weights, at 1 and 2 threads, for each architecture; the Eigen engine's GFLOP/s beside a
// plain Eigen matrix product. Goals: simple-semantic < 1 ms and >= 1.5x LibTorch; the embedded model
// < 20 ms; the full-size mask model at least as fast as LibTorch and >= half the GEMM throughput.
// VRD-RANS at the paper's size (64×64 masks, 512-channel map) and CPU-sized (32×32, builtin map).

#include <map>
#include <random>

#include <Eigen/Dense>
#include <opencv2/core.hpp>
#include <benchmark/benchmark.h>

#include "core/train/trainer.h"

namespace {

using namespace ogsgg;

ModelSpec specFor(int which) {
  ModelSpec s;
  s.predicates = {"a", "b", "c", "d", "e", "f", "g", "h"};
  s.vectorDim = 250;
  if (which == 0) {
    s.architecture = "simple-semantic";
    s.hidden = 800;
  } else if (which == 1) {  // the paper's full size
    s.architecture = "simple-semantic-positional";
    s.hidden = 1200;
  } else if (which == 2) {  // the embedded, CPU-sized variant
    s.architecture = "simple-semantic-positional";
    s.hidden = 512;
    s.maskSize = 32;
    s.maskChannels = {32, 64, 32};
    s.maskDense = 128;
  } else {  // VRD-RANS: 3 = the paper's widths and mask, a 512-channel map (YOLOv4's); 4 = CPU-sized mask, builtin map
    const std::vector<std::string> predicates = s.predicates;
    s = ModelSpec::defaults("vrd-rans");
    s.predicates = predicates;
    s.backbone = {"opencv-dnn", "yolov4.cfg", "yolov4.weights", "conv_76", 416, 512};  // only described: the map is random
    if (which == 4) {
      s.backbone = BackboneSpec{};
      s.maskSize = 32;
      s.maskChannels = {32, 64, 32};
      s.backbone.channels = 32;
    }
  }
  return s;
}

const char* nameFor(int which) {
  const char* names[] = {"simple-semantic", "semantic-positional-64", "embedded-32", "vrd-rans-64-c512", "vrd-rans-32-builtin"};
  return names[which];
}

struct Case {
  SafeTensors weights;
  FeatureMap features;
  std::vector<std::vector<float>> vectors;
  std::vector<Box> boxes;
};

const Case& caseFor(int which) {
  static std::map<int, Case> cases;
  auto it = cases.find(which);
  if (it != cases.end()) return it->second;
  Case c;
  c.weights = randomWeights(specFor(which), 3);
  std::mt19937 rng(4);
  c.features.channels = specFor(which).backbone.channels;
  for (int i = 0; i < c.features.channels * kFeatureCells; ++i) c.features.data.push_back(std::uniform_real_distribution<float>(0, 1)(rng));
  std::normal_distribution<float> g(0, 1);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 10; ++i) {
    std::vector<float> v(250);
    for (float& x : v) x = g(rng);
    c.vectors.push_back(v);
    c.boxes.push_back({u(rng) * 400, u(rng) * 300, 40 + u(rng) * 200, 40 + u(rng) * 150});
  }
  return cases.emplace(which, std::move(c)).first->second;
}

// Multiply-adds ×2 of one forward pass over the 90 pairs.
double flops(const ModelSpec& s, int n) {
  const double pairs = n * (n - 1), V = s.vectorDim, H = s.hidden, P = static_cast<double>(s.predicates.size());
  double f = 0;
  if (s.hasMask()) {
    const double M = s.maskSize, c1 = s.maskChannels[0], c2 = s.maskChannels[1], c3 = s.maskChannels[2], ff = s.maskFeature(), Md = s.maskDense;
    f += 2 * c1 * 25 * (M / 2) * (M / 2) * 2 * n;        // conv1, per object and channel
    f += 2 * c2 * c1 * 25 * (M / 4) * (M / 4) * pairs;  // conv2
    f += 2 * c3 * c2 * 64 * ff * ff * pairs;            // conv3
    f += 2 * Md * c3 * ff * ff * pairs;
    if (s.positional()) f += 2 * H * Md * pairs;
  }
  if (!s.rans()) return f + 2 * H * V * 2 * n + 2 * P * H * pairs + H * pairs;
  const double Sw = s.semanticWidth, S = s.stateSize, C = s.backbone.channels, NV = s.nonVisual();
  f += 2 * Sw * V * 2 * n + 2 * Sw * Sw * pairs + 2 * (P + H) * NV * pairs;  // semantic branch; non-visual parts, once
  const double iteration = 2 * H * C + 2 * S * H + 2 * 3 * S * S * 2 + 2 * 512 * S + 2 * 512 * 512 * 2 + 2 * 100 * 512 + 2 * C * 100 + 2 * P * C;
  return f + s.iterations * iteration * pairs;
}

void BM_Eigen(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0)), threads = static_cast<int>(state.range(1));
  const Case& c = caseFor(which);
  auto model = SceneGraphModel::fromTensors(c.weights, "bench");
  if (!model) std::abort();
  const FeatureMap* f = model->spec().rans() ? &c.features : nullptr;
  for (auto _ : state) benchmark::DoNotOptimize(model->predict(c.vectors, c.boxes, 640, 480, f, {threads, {}}).data().data());
  state.SetLabel(nameFor(which));
  state.counters["GFLOP/s"] = benchmark::Counter(flops(model->spec(), 10) / 1e9, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Torch(benchmark::State& state) {
  const int which = static_cast<int>(state.range(0)), threads = static_cast<int>(state.range(1));
  const Case& c = caseFor(which);
  const TorchPredictor torch(c.weights);
  const FeatureMap* f = specFor(which).rans() ? &c.features : nullptr;
  for (auto _ : state) benchmark::DoNotOptimize(torch.predict(c.vectors, c.boxes, 640, 480, threads, f).data().data());
  state.SetLabel(nameFor(which));
}

void BM_EigenGemm(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::MatrixXf a = Eigen::MatrixXf::Random(n, n), b = Eigen::MatrixXf::Random(n, n);
  Eigen::MatrixXf c(n, n);
  for (auto _ : state) {
    c.noalias() = a * b;
    benchmark::DoNotOptimize(c.data());
  }
  state.counters["GFLOP/s"] = benchmark::Counter(2.0 * n * n * n / 1e9, benchmark::Counter::kIsIterationInvariantRate);
}

// The builtin backbone on a decoded 640×480 sample image.
void BM_BuiltinBackbone(benchmark::State& state) {
  auto image = readImage(OGSGG_SOURCE_DIR "/sample_data/teresa-like/images/1.png");
  if (!image) std::abort();
  const auto backbone = builtinBackbone();
  for (auto _ : state) benchmark::DoNotOptimize(backbone->features(*image).value().data.data());
}

void args(benchmark::internal::Benchmark* b) {
  for (int which : {0, 1, 2, 3, 4})
    for (int threads : {1, 2}) b->Args({which, threads});
}

BENCHMARK(BM_Eigen)->Apply(args)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_Torch)->Apply(args)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BuiltinBackbone)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EigenGemm)->Arg(512)->Arg(1024)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
