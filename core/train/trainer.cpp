#include "core/train/trainer.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <sstream>
#include <fstream>
#include <numeric>
#include <limits>
#include <optional>
#include <random>
#include <thread>

#include <torch/torch.h>

#ifdef __GLIBC__
#include <malloc.h>
#endif

#include "core/model/box_mask.h"
#include "core/scene/image_files.h"
#include "core/train/checkpoint.h"
#include "core/train/loss_curve.h"
#include "core/util/atomic_file.h"
#include "core/util/text.h"

namespace ogsgg {
namespace {

struct NetImpl : torch::nn::Module {
  explicit NetImpl(const ModelSpec& s) : spec(s) {
    const int64_t V = s.vectorDim, H = s.hidden, P = static_cast<int64_t>(s.predicates.size());
    if (s.hasMask()) {
      const auto& c = s.maskChannels;
      conv1 = register_module("conv1", torch::nn::Conv2d(torch::nn::Conv2dOptions(2, c[0], 5).stride(2).padding(2)));
      conv2 = register_module("conv2", torch::nn::Conv2d(torch::nn::Conv2dOptions(c[0], c[1], 5).stride(2).padding(2)));
      conv3 = register_module("conv3", torch::nn::Conv2d(torch::nn::Conv2dOptions(c[1], c[2], 8)));
      maskfc = register_module("maskfc", torch::nn::Linear(static_cast<int64_t>(c[2]) * s.maskFeature() * s.maskFeature(), s.maskDense));
    }
    if (s.rans()) {
      const int64_t Sw = s.semanticWidth, S = s.stateSize, in = s.nonVisual() + s.backbone.channels;
      auto bn = [&](const char* name, int64_t n) { return register_module(name, torch::nn::BatchNorm1d(torch::nn::BatchNorm1dOptions(n).eps(s.bnEps))); };
      semFc1 = register_module("sem_fc1", torch::nn::Linear(2 * V, Sw));
      semBn1 = bn("sem_bn1", Sw);
      semFc2 = register_module("sem_fc2", torch::nn::Linear(Sw, Sw));
      semBn2 = bn("sem_bn2", Sw);
      scoreFc = register_module("score_fc", torch::nn::Linear(in, P));
      itFc1 = register_module("it_fc1", torch::nn::Linear(in, H));
      itBn1 = bn("it_bn1", H);
      itFc2 = register_module("it_fc2", torch::nn::Linear(H, S));
      itBn2 = bn("it_bn2", S);
      gru = register_module("gru", torch::nn::GRUCell(S, S));
      const int64_t widths[] = {S, 128, 32, 8, 1};
      for (int i = 0; i < 4; ++i)
        deconv[i] = register_module("deconv" + std::to_string(i + 1),
                                    torch::nn::ConvTranspose2d(torch::nn::ConvTranspose2dOptions(widths[i], widths[i + 1], 3).stride(2).padding(1).output_padding(1)));
      return;
    }
    const int64_t Md = s.positional() ? s.maskDense : 0;
    fc1 = register_module("fc1", torch::nn::Linear(2 * V + Md, H));
    bn1 = register_module("bn1", torch::nn::BatchNorm1d(torch::nn::BatchNorm1dOptions(H).eps(s.bnEps)));
    fc2 = register_module("fc2", torch::nn::Linear(H, P));
  }
  torch::Tensor maskVector(const torch::Tensor& masks) {
    torch::Tensor m = torch::relu(conv1->forward(masks));
    m = torch::relu(conv2->forward(m));
    m = torch::relu(conv3->forward(m));
    return torch::relu(maskfc->forward(m.flatten(1)));
  }
  // features: [N, C, 100] (VRD-RANS only).
  torch::Tensor forward(const torch::Tensor& s1, const torch::Tensor& s2, const torch::Tensor& masks, const torch::Tensor& features) {
    torch::Tensor x = torch::cat({s1, s2}, 1);
    if (spec.rans()) return forwardRans(x, masks, features);
    if (spec.positional()) x = torch::cat({x, maskVector(masks)}, 1);
    return fc2->forward(bn1->forward(torch::relu(fc1->forward(x))));
  }
  // deconv[i] as one batched matrix product and col2im (fold): the same result as its forward(), but
  // LibTorch 1.13's CPU transposed convolution runs a matrix-vector product per sample, which on these
  // 1×1…8×8 maps makes training several times slower.
  torch::Tensor transposedConv(int i, const torch::Tensor& x) {
    namespace F = torch::nn::functional;
    const torch::Tensor& w = deconv[i]->weight;  // [C_in, C_out, 3, 3]
    const int64_t N = x.size(0), cin = x.size(1), side = x.size(2), cout = w.size(1);
    const torch::Tensor cols = torch::matmul(w.reshape({cin, cout * 9}).t(), x.reshape({N, cin, side * side}));  // [N, C_out·9, side²]
    const torch::Tensor y = F::fold(cols, F::FoldFuncOptions({2 * side, 2 * side}, {3, 3}).stride(2).padding(1));
    return y + deconv[i]->bias.view({1, cout, 1, 1});
  }
  torch::Tensor forwardRans(const torch::Tensor& words, const torch::Tensor& masks, const torch::Tensor& features) {
    namespace F = torch::nn::functional;
    const torch::Tensor sem = semBn2->forward(torch::relu(semFc2->forward(semBn1->forward(torch::relu(semFc1->forward(words))))));
    const torch::Tensor nonvis = torch::cat({maskVector(masks), sem}, 1);
    const int64_t N = words.size(0);
    torch::Tensor vis = features.mean(2);
    torch::Tensor sum = scoreFc->forward(torch::cat({nonvis, vis}, 1));
    torch::Tensor h = torch::zeros({N, spec.stateSize});
    for (int it = 0; it < spec.iterations; ++it) {
      torch::Tensor x = itBn1->forward(torch::relu(itFc1->forward(torch::cat({nonvis, vis}, 1))));
      x = itBn2->forward(torch::relu(itFc2->forward(x)));
      h = gru->forward(x, h);
      torch::Tensor a = h.view({N, spec.stateSize, 1, 1});
      for (int i = 0; i < 3; ++i) a = torch::relu(transposedConv(i, a));
      a = transposedConv(3, a);  // [N, 1, 16, 16]
      a = F::interpolate(a, F::InterpolateFuncOptions().size(std::vector<int64_t>{kFeatureSide, kFeatureSide}).mode(torch::kBilinear).align_corners(false));
      const torch::Tensor attention = torch::softmax(a.view({N, kFeatureCells}), 1);
      vis = torch::bmm(features, attention.unsqueeze(2)).squeeze(2);
      sum = sum + scoreFc->forward(torch::cat({nonvis, vis}, 1));
    }
    return sum / static_cast<double>(spec.iterations + 1);
  }
  ModelSpec spec;
  torch::nn::Linear fc1{nullptr}, fc2{nullptr}, maskfc{nullptr};
  torch::nn::BatchNorm1d bn1{nullptr};
  torch::nn::Conv2d conv1{nullptr}, conv2{nullptr}, conv3{nullptr};
  torch::nn::Linear semFc1{nullptr}, semFc2{nullptr}, scoreFc{nullptr}, itFc1{nullptr}, itFc2{nullptr};
  torch::nn::BatchNorm1d semBn1{nullptr}, semBn2{nullptr}, itBn1{nullptr}, itBn2{nullptr};
  torch::nn::GRUCell gru{nullptr};
  torch::nn::ConvTranspose2d deconv[4] = {nullptr, nullptr, nullptr, nullptr};
};
TORCH_MODULE(Net);

SafeTensors toSafeTensors(Net& net) {
  SafeTensors st;
  st.metadata["ogsgg"] = net->spec.toJson();
  auto put = [&](const std::string& name, const torch::Tensor& t) {
    const torch::Tensor c = t.detach().to(torch::kCPU, torch::kFloat32).contiguous();
    Tensor out;
    for (int64_t d : c.sizes()) out.shape.push_back(static_cast<size_t>(d));
    out.data.assign(c.data_ptr<float>(), c.data_ptr<float>() + c.numel());
    st.tensors[name] = std::move(out);
  };
  for (const auto& p : net->named_parameters()) put(p.key(), p.value());
  for (const auto& b : net->named_buffers())
    if (b.key().find("num_batches_tracked") == std::string::npos) put(b.key(), b.value());
  return st;
}

Status fromSafeTensors(Net& net, const SafeTensors& st) {
  torch::NoGradGuard guard;
  auto load = [&](const std::string& name, torch::Tensor& t) -> Status {
    auto it = st.tensors.find(name);
    if (it == st.tensors.end()) return makeError("weights have no tensor " + name);
    std::vector<size_t> want;
    for (int64_t d : t.sizes()) want.push_back(static_cast<size_t>(d));
    if (it->second.shape != want || static_cast<int64_t>(it->second.numel()) != t.numel()) {
      auto text = [](const std::vector<size_t>& shape) {
        std::string out = "[";
        for (size_t i = 0; i < shape.size(); ++i) out += (i ? ", " : "") + std::to_string(shape[i]);
        return out + "]";
      };
      return makeError("tensor " + name + " has shape " + text(it->second.shape) + ", the network's is " + text(want));
    }
    t.copy_(torch::from_blob(const_cast<float*>(it->second.data.data()), t.sizes(), torch::kFloat32));
    return okStatus();
  };
  for (auto& p : net->named_parameters())
    if (auto s = load(p.key(), p.value()); !s) return s;
  for (auto& b : net->named_buffers())
    if (b.key().find("num_batches_tracked") == std::string::npos)
      if (auto s = load(b.key(), b.value()); !s) return s;
  return okStatus();
}

// Inputs of chosen pair rows of one image.
struct Batch {
  torch::Tensor s1, s2, masks, features, targets;
};

// A feature map as a [C, 100] tensor (an empty tensor when there is none).
torch::Tensor featureTensor(const FeatureMap* f) {
  if (!f) return torch::empty({0});
  return torch::from_blob(const_cast<float*>(f->data.data()), {f->channels, kFeatureCells}, torch::kFloat32).clone();
}

Batch makeBatch(const ModelSpec& spec, const std::vector<std::vector<float>>& vecs, const std::vector<std::vector<float>>& masks,
                const torch::Tensor& features, const SceneGraph& g, const std::vector<int>& rows, int predicates) {
  const int n = static_cast<int>(g.objects.size());
  const int64_t N = static_cast<int64_t>(rows.size()), V = spec.vectorDim;
  Batch b;
  b.s1 = torch::empty({N, V});
  b.s2 = torch::empty({N, V});
  b.targets = torch::zeros({N, predicates});
  const int M = spec.maskSize;
  if (spec.hasMask()) b.masks = torch::empty({N, 2, M, M});
  b.features = spec.rans() ? features.unsqueeze(0).expand({N, features.size(0), features.size(1)}) : torch::empty({0});
  for (int64_t k = 0; k < N; ++k) {
    const auto [s, o] = ScoreTable::pairOf(rows[static_cast<size_t>(k)], n);
    std::copy(vecs[static_cast<size_t>(s)].begin(), vecs[static_cast<size_t>(s)].end(), b.s1[k].data_ptr<float>());
    std::copy(vecs[static_cast<size_t>(o)].begin(), vecs[static_cast<size_t>(o)].end(), b.s2[k].data_ptr<float>());
    if (spec.hasMask()) {
      float* dst = b.masks[k].data_ptr<float>();
      std::copy(masks[static_cast<size_t>(s)].begin(), masks[static_cast<size_t>(s)].end(), dst);
      std::copy(masks[static_cast<size_t>(o)].begin(), masks[static_cast<size_t>(o)].end(), dst + M * M);
    }
    for (const Triplet& t : g.triplets)
      if (t.s == s && t.o == o) b.targets[k][t.p] = 1.0f;
  }
  if (!spec.hasMask()) b.masks = torch::empty({0});
  return b;
}

torch::Tensor torchRankingLoss(const torch::Tensor& scores, const torch::Tensor& targets) {
  const torch::Tensor flat = scores.flatten(), t = targets.flatten();
  const torch::Tensor pos = flat.masked_select(t > 0.5), neg = flat.masked_select(t < 0.5);
  if (pos.numel() == 0 || neg.numel() == 0) return (flat * 0).sum();
  // Σ over (negative i, positive j) of max(0, 1 − (ŷj − ŷi)), divided by the number of cells.
  return torch::relu(1 - (pos.unsqueeze(1) - neg.unsqueeze(0))).sum() / static_cast<double>(flat.numel());
}

struct Prepared {
  std::vector<std::vector<std::vector<float>>> vectors, masks;  // per image, per object
  std::vector<torch::Tensor> features;                          // per image (VRD-RANS)
};

Result<Prepared> prepare(const Dataset& ds, const SemanticVectors& vectors, const ModelSpec& spec, const std::string& imageDir) {
  Prepared p;
  std::unique_ptr<FeatureBackbone> backbone;
  if (spec.rans()) {
    if (imageDir.empty()) return makeError("VRD-RANS trains on images: give the folder of the dataset's images");
    auto b = makeBackbone(spec.backbone);
    if (!b) return b.error();
    backbone = std::move(b).value();
  }
  for (const SceneGraph& g : ds.images) {
    auto v = classVectors(g, ds.classes.names(), vectors);
    if (!v) return v.error();
    p.vectors.push_back(std::move(v).value());
    std::vector<std::vector<float>> m;
    if (spec.hasMask())
      for (const SceneObject& o : g.objects) m.push_back(boxMask(o.box, g.width, g.height, spec.maskSize));
    p.masks.push_back(std::move(m));
    if (backbone) {
      auto file = findImage(imageDir, g.id);
      if (!file) return file.error();
      auto f = backbone->featuresOfFile(*file);
      if (!f) return f.error();
      p.features.push_back(featureTensor(&*f));
    } else {
      p.features.push_back(torch::empty({0}));
    }
  }
  return p;
}

}  // namespace

Status TrainOptions::check() const {
  if (epochs < 1) return makeError("epochs must be at least 1");
  // A rate past 1 (or inf, NaN) makes AdamW's weights non-finite within a step or two.
  if (!(learningRate > 0 && learningRate <= 1)) return makeError("lr must be above 0 and at most 1, got " + std::to_string(learningRate));
  if (!(weightDecay >= 0 && weightDecay <= 1)) return makeError("wd must be from 0 to 1, got " + std::to_string(weightDecay));
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (threads < 0 || threads > std::max(64, 4 * cores))
    return makeError("threads must be from 0 (automatic) to " + std::to_string(std::max(64, 4 * cores)) + ", got " + std::to_string(threads));
  if (patience < 1) return makeError("patience must be at least 1");
  if (resume && checkpointDir.empty()) return makeError("resume needs a checkpoint folder");
  if (gradAccum < 1) return makeError("grad-accum must be at least 1, got " + std::to_string(gradAccum));
  if (device != "cpu" && !device.starts_with("cuda"))
    return makeError("device must be cpu or cuda[:index], got \"" + device + "\"");
  return okStatus();
}

std::vector<int> sampleMinibatch(const SceneGraph& g, unsigned seed, int size, int positives) {
  const int n = static_cast<int>(g.objects.size());
  std::vector<int> out;
  if (n < 2) return out;
  std::vector<int> pos, neg;
  std::vector<bool> annotated(static_cast<size_t>(n * (n - 1)), false);
  for (const Triplet& t : g.triplets)
    if (t.s != t.o) annotated[static_cast<size_t>(ScoreTable::rowOf(t.s, t.o, n))] = true;
  for (int r = 0; r < n * (n - 1); ++r) (annotated[static_cast<size_t>(r)] ? pos : neg).push_back(r);
  std::mt19937 rng(seed);
  std::shuffle(pos.begin(), pos.end(), rng);
  std::shuffle(neg.begin(), neg.end(), rng);
  for (int r : pos)
    if (static_cast<int>(out.size()) < positives) out.push_back(r);
  for (int r : neg)
    if (static_cast<int>(out.size()) < size) out.push_back(r);
  // Still short (a small image): random duplicates of the pairs already in.
  const size_t distinct = out.size();
  std::uniform_int_distribution<size_t> any(0, distinct - 1);
  while (static_cast<int>(out.size()) < size) out.push_back(out[any(rng)]);
  return out;
}

double rankingLoss(const std::vector<float>& scores, const std::vector<float>& targets, int pairs, int predicates, std::vector<float>* gradient) {
  const size_t cells = static_cast<size_t>(pairs) * static_cast<size_t>(predicates);
  if (gradient) gradient->assign(cells, 0.f);
  double loss = 0;
  for (size_t j = 0; j < cells; ++j) {
    if (targets[j] < 0.5f) continue;
    for (size_t i = 0; i < cells; ++i) {
      if (targets[i] > 0.5f) continue;
      const double margin = 1.0 - (static_cast<double>(scores[j]) - scores[i]);
      if (margin <= 0) continue;
      loss += margin;
      if (gradient) {
        (*gradient)[j] -= 1.0f / static_cast<float>(cells);
        (*gradient)[i] += 1.0f / static_cast<float>(cells);
      }
    }
  }
  return loss / static_cast<double>(cells);
}

SafeTensors randomWeights(const ModelSpec& spec, unsigned seed) {
  torch::manual_seed(seed);
  Net net(spec);
  torch::NoGradGuard guard;
  for (auto& b : net->named_buffers()) {
    if (b.key().find("running_mean") != std::string::npos) b.value().normal_(0, 0.1);
    if (b.key().find("running_var") != std::string::npos) b.value().uniform_(0.5, 1.5);
  }
  for (auto& p : net->named_parameters()) {
    if (p.key().find("bn") == std::string::npos) continue;
    if (p.key().find(".weight") != std::string::npos) p.value().uniform_(0.5, 1.5);
    else p.value().normal_(0, 0.1);
  }
  return toSafeTensors(net);
}

struct TorchPredictor::Impl {
  ModelSpec spec;
  Net net{nullptr};
};

TorchPredictor::TorchPredictor(const SafeTensors& weights) : m_impl(std::make_unique<Impl>()) {
  m_impl->spec = *ModelSpec::fromJson(weights.metadata.at("ogsgg"), "weights");
  m_impl->net = Net(m_impl->spec);
  (void)fromSafeTensors(m_impl->net, weights);
  m_impl->net->eval();
}

TorchPredictor::~TorchPredictor() = default;

ScoreTable TorchPredictor::predict(const std::vector<std::vector<float>>& vectors, const std::vector<Box>& boxes, int width, int height,
                                   int threads, const FeatureMap* features) const {
  torch::set_num_threads(std::max(1, threads));
  torch::NoGradGuard guard;
  const ModelSpec& spec = m_impl->spec;
  const int n = static_cast<int>(vectors.size());
  ScoreTable out(n, static_cast<int>(spec.predicates.size()), 0.f);
  if (n < 2) return out;
  std::vector<int> rows(static_cast<size_t>(n * (n - 1)));
  std::iota(rows.begin(), rows.end(), 0);
  std::vector<std::vector<float>> masks;
  if (spec.hasMask())
    for (const Box& b : boxes) masks.push_back(boxMask(b, width, height, spec.maskSize));
  SceneGraph g;
  g.objects.resize(static_cast<size_t>(n));
  const Batch b = makeBatch(spec, vectors, masks, featureTensor(features), g, rows, static_cast<int>(spec.predicates.size()));
  const torch::Tensor y = m_impl->net->forward(b.s1, b.s2, b.masks, b.features).contiguous();
  std::copy(y.data_ptr<float>(), y.data_ptr<float>() + y.numel(), out.data().begin());
  return out;
}

ScoreTable torchPredict(const SafeTensors& weights, const std::vector<std::vector<float>>& vectors, const std::vector<Box>& boxes, int width,
                        int height, int threads, const FeatureMap* features) {
  return TorchPredictor(weights).predict(vectors, boxes, width, height, threads, features);
}

namespace {

// One optimizer step's sums over the ranks: every parameter's gradient, then every batch-norm running statistic,
// as one buffer and one all-reduce, written back; the statistics become their mean over the step's images. In one
// process (--grad-accum) the gradients are already the step's, and only the statistics are averaged.
class StepReducer {
 public:
  StepReducer(Net& net, ProcessGroup* group) : m_net(net), m_group(group) {
    // Batch-norm running statistics (not num_batches_tracked, which nothing reads: momentum is set).
    for (auto& b : net->named_buffers())
      if (b.key().find("num_batches_tracked") == std::string::npos) m_stats.push_back(b.value());
    for (const auto& p : net->parameters()) m_flatSize += static_cast<size_t>(p.numel());
    for (const auto& t : m_stats) m_flatSize += static_cast<size_t>(t.numel());
  }
  std::vector<torch::Tensor>& stats() { return m_stats; }
  /** Values in each step's all-reduce (0 in one process). */
  size_t floats() const { return m_group ? m_flatSize : 0; }

  Status reduce(const std::vector<torch::Tensor>& statSums, double images) {
    torch::NoGradGuard guard;
    if (!m_group) {
      for (size_t k = 0; k < m_stats.size(); ++k) m_stats[k].copy_(statSums[k] / images);
      return okStatus();
    }
    m_flat.assign(m_flatSize, 0.f);
    size_t at = 0;
    auto put = [&](const torch::Tensor& t) {
      if (t.defined()) {
        const torch::Tensor c = t.detach().to(torch::kCPU, torch::kFloat32).contiguous();
        std::copy(c.data_ptr<float>(), c.data_ptr<float>() + c.numel(), m_flat.begin() + static_cast<std::ptrdiff_t>(at));
      }
    };
    for (const auto& p : m_net->parameters()) put(p.grad()), at += static_cast<size_t>(p.numel());
    for (size_t k = 0; k < m_stats.size(); ++k) put(statSums[k]), at += static_cast<size_t>(m_stats[k].numel());
    if (auto s = m_group->allreduceSum(m_flat.data(), m_flat.size()); !s) return s;
    at = 0;
    auto view = [&](const torch::Tensor& like) { return torch::from_blob(m_flat.data() + at, like.sizes(), torch::kFloat32).to(like.device()); };
    for (auto& p : m_net->parameters()) {
      const torch::Tensor summed = view(p);
      if (p.grad().defined()) p.mutable_grad().copy_(summed);
      else p.mutable_grad() = summed.clone();
      at += static_cast<size_t>(p.numel());
    }
    for (auto& t : m_stats) t.copy_(view(t) / images), at += static_cast<size_t>(t.numel());
    return okStatus();
  }

 private:
  Net& m_net;
  ProcessGroup* m_group;
  std::vector<torch::Tensor> m_stats;
  size_t m_flatSize = 0;
  std::vector<float> m_flat;
};

// The mean loss over the validation images (eval mode, no gradients); in a distributed run each rank takes
// every W-th one and the sums are added up, so every rank sees the same number.
Result<double> meanValidationLoss(Net& net, const Dataset& val, const Prepared& in, const ModelSpec& spec, unsigned seed, ProcessGroup* group,
                                  const std::function<torch::Tensor(const Batch&)>& lossOf) {
  const int world = group ? group->size() : 1, me = group ? group->rank() : 0, P = static_cast<int>(spec.predicates.size());
  net->eval();
  std::vector<double> sumCount{0, 0};
  {
    torch::NoGradGuard guard;
    int eligible = 0;
    for (size_t i = 0; i < val.images.size(); ++i) {
      const SceneGraph& g = val.images[i];
      if (g.objects.size() < 2 || g.triplets.empty()) continue;
      if (eligible++ % world != me) continue;
      const auto rows = sampleMinibatch(g, seed ^ static_cast<unsigned>(i * 7919));
      const Batch b = makeBatch(spec, in.vectors[i], in.masks[i], in.features[i], g, rows, P);
      sumCount[0] += lossOf(b).item<double>();
      sumCount[1] += 1;
    }
  }
  net->train();
  if (group)
    if (auto s = group->allreduceSum(sumCount.data(), sumCount.size()); !s) return s.error();
  return sumCount[1] > 0 ? sumCount[0] / sumCount[1] : 0.0;
}

struct StepTotals {
  double lossSum = 0, images = 0;  // this rank's
  double allreduceSeconds = 0;
  size_t steps = 0;
};

// One epoch's optimizer steps over `order` (shuffled): a step takes the next W x gradAccum images, position j of
// the step going to rank j % W; each image's loss is divided by the step's image count, so the summed gradient is
// the step's mean. With several images in a step, each one's forward starts from the step's running statistics,
// and the statistics become the mean of their updates (on every rank the same, as the gradients).
Result<StepTotals> trainSteps(Net& net, torch::optim::AdamW& optimizer, StepReducer& reducer, const Dataset& train, const Prepared& in,
                              const ModelSpec& spec, const std::vector<size_t>& order, const std::vector<unsigned>& seeds, const TrainOptions& options,
                              const std::function<torch::Tensor(const Batch&)>& lossOf) {
  ProcessGroup* const group = options.group;
  const int world = group ? group->size() : 1, me = group ? group->rank() : 0, P = static_cast<int>(spec.predicates.size());
  const size_t perStep = static_cast<size_t>(world) * static_cast<size_t>(options.gradAccum);
  const bool shared = perStep > 1;
  std::vector<torch::Tensor>& stats = reducer.stats();
  StepTotals totals;
  for (size_t first = 0; first < order.size(); first += perStep, ++totals.steps) {
    if (options.cancelled && options.cancelled()) return cancelledError("training");
    const size_t inStep = std::min(perStep, order.size() - first);
    optimizer.zero_grad();
    std::vector<torch::Tensor> start, statSums;
    if (shared)
      for (const auto& t : stats) start.push_back(t.detach().clone()), statSums.push_back(torch::zeros_like(t));
    for (size_t j = static_cast<size_t>(me); j < inStep; j += static_cast<size_t>(world)) {
      const size_t i = order[first + j];
      const SceneGraph& g = train.images[i];
      const Batch b = makeBatch(spec, in.vectors[i], in.masks[i], in.features[i], g, sampleMinibatch(g, seeds[first + j]), P);
      if (shared) {
        torch::NoGradGuard guard;
        for (size_t k = 0; k < stats.size(); ++k) stats[k].copy_(start[k]);
      }
      torch::Tensor loss = lossOf(b);
      (inStep == 1 ? loss : loss / static_cast<double>(inStep)).backward();
      if (shared) {
        torch::NoGradGuard guard;
        for (size_t k = 0; k < stats.size(); ++k) statSums[k] += stats[k];
      }
      totals.lossSum += loss.item<double>();
      totals.images += 1;
    }
    if (shared) {
      const auto t0 = std::chrono::steady_clock::now();
      if (auto s = reducer.reduce(statSums, static_cast<double>(inStep)); !s) return s.error();
      totals.allreduceSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    }
    optimizer.step();
  }
  return totals;
}

// Every rank must hold the same weights (same updates from the same summed gradients): element-wise largest
// and smallest over the ranks must agree before rank 0 writes them.
Status sameOnEveryRank(const SafeTensors& weights, ProcessGroup* group) {
  if (!group) return okStatus();
  std::vector<double> hi, lo;
  for (const auto& [name, t] : weights.tensors)
    for (float x : t.data) hi.push_back(x);
  lo = hi;
  if (auto s = group->allreduceMax(hi.data(), hi.size()); !s) return s;
  if (auto s = group->allreduceMin(lo.data(), lo.size()); !s) return s;
  double spread = 0;
  for (size_t i = 0; i < hi.size(); ++i) spread = std::max(spread, hi[i] - lo[i]);
  if (!(spread == 0))
    return makeError("distributed training: the ranks' weights differ by up to " + std::to_string(spread) +
                     " after training (they must be identical; is every rank given the same data and options?)");
  return okStatus();
}

// Weights that are not finite (a loss that diverged) are no model: say so instead of writing them.
Status finiteWeights(const SafeTensors& weights, size_t epochs) {
  for (const auto& [name, t] : weights.tensors)
    for (float x : t.data)
      if (!std::isfinite(x))
        return makeError("training diverged: tensor " + name + " holds non-finite values (NaN or inf) after " + std::to_string(epochs) +
                         " epochs; try a smaller --lr");
  return okStatus();
}

// LibTorch's message carries a backtrace: its first line says what is wrong.
std::string firstLine(const std::exception& e) {
  std::string first = e.what();
  return printable(first.substr(0, first.find('\n')), 200);
}

Status loadOptimizer(torch::optim::AdamW& optimizer, const std::string& file) {
  // A FIFO or a device as optimizer.pt would block LibTorch's reader forever.
  if (const std::string why = fileProblem(file); !why.empty()) return makeFileError(file, why);
  try {
    torch::load(optimizer, file);
  } catch (const std::exception& e) {
    return makeFileError(file, "cannot be read as this network's optimizer state: " + firstLine(e));
  }
  return okStatus();
}

/** The optimizer state serialised in memory, then saved atomically (LibTorch's own file writing is neither checked nor atomic). */
Status saveOptimizer(const torch::optim::AdamW& optimizer, const std::string& file) {
  std::ostringstream bytes;
  try {
    torch::save(optimizer, bytes);
  } catch (const std::exception& e) {
    return makeFileError(file, "the optimizer state cannot be serialised: " + firstLine(e));
  }
  return writeFileAtomic(file, bytes.str());
}

}  // namespace

Result<SafeTensors> trainModel(const Dataset& train, const Dataset& val, const SemanticVectors& vectors, const TrainOptions& options,
                               const std::function<void(const EpochReport&)>& progress) {
  if (auto s = options.check(); !s) return s.error();
  ModelSpec spec = options.spec;
  spec.predicates = train.predicates.names();
  spec.vectorDim = vectors.dim();
  if (auto s = spec.check(); !s) return s.error();
  auto trainIn = prepare(train, vectors, spec, options.trainImages);
  if (!trainIn) return trainIn.error();
  auto valIn = prepare(val, vectors, spec, options.valImages);
  if (!valIn) return valIn.error();
#ifdef __GLIBC__
  // LibTorch allocates and frees the same large blocks every step; glibc would hand them back to the
  // kernel each time (mmap/trim) and page-fault them in again: keeping them doubles training speed here.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  torch::manual_seed(options.seed);
  // Measured on this 2-core machine: the small networks train 2–3× faster on one thread than on two
  // (their matrices are too small to split); only the full-size mask branch gains from more.
  const int autoThreads = spec.hasMask() && spec.maskSize >= 64 ? std::max(1, static_cast<int>(std::thread::hardware_concurrency())) : 1;
  torch::set_num_threads(options.threads > 0 ? options.threads : autoThreads);
  // CUDA: written for a CUDA build of LibTorch; Debian's libtorch-dev is CPU-only, and these machines have no GPU.
  if (options.device != "cpu" && !torch::cuda::is_available())
    return makeError("--device " + options.device + ": this LibTorch has no CUDA (Debian's libtorch-dev is built for the CPU only)");
  const torch::Device device(options.device);
  Net net(spec);
  net->to(device);
  torch::optim::AdamW optimizer(net->parameters(), torch::optim::AdamWOptions(options.learningRate).weight_decay(options.weightDecay));
  ProcessGroup* const group = options.group;
  const bool writer = !group || group->rank() == 0;  // rank 0 alone writes loss files and checkpoints
  auto forward = [&](const Batch& b) {
    if (device.is_cpu()) return net->forward(b.s1, b.s2, b.masks, b.features);
    return net->forward(b.s1.to(device), b.s2.to(device), b.masks.to(device), b.features.to(device));
  };
  auto lossOf = [&](const Batch& b) { return torchRankingLoss(forward(b), device.is_cpu() ? b.targets : b.targets.to(device)); };
  // Sums every rank's values in place (a no-op in one process).
  auto sumOverRanks = [&](std::vector<double>& v) -> Status { return group ? group->allreduceSum(v.data(), v.size()) : okStatus(); };
  StepReducer reducer(net, group);
  std::vector<size_t> order;
  for (size_t i = 0; i < train.images.size(); ++i)
    if (train.images[i].objects.size() >= 2 && !train.images[i].triplets.empty()) order.push_back(i);
  if (order.empty()) return makeError("the training set has no image with two objects and a triplet");
  auto validationLoss = [&]() { return meanValidationLoss(net, val, *valIn, spec, options.seed, group, lossOf); };
  std::optional<SafeTensors> best;
  double bestLoss = std::numeric_limits<double>::infinity();
  int sinceBest = 0, firstEpoch = 1;
  std::vector<EpochReport> history;
  if (options.resume) {
    auto saved = Checkpoint::read(options.checkpointDir, options.epochs, options.patience);
    if (!saved) return saved.error();
    if (auto s = fromSafeTensors(net, saved->last); !s) return makeFileError(Checkpoint::lastPath(options.checkpointDir), s.error().message);
    if (auto s = loadOptimizer(optimizer, Checkpoint::optimizerPath(options.checkpointDir)); !s) return s.error();
    firstEpoch = saved->epoch + 1;
    bestLoss = saved->bestLoss;
    sinceBest = saved->sinceBest;
    history = std::move(saved->history);
    best = std::move(saved->best);
  }
  // The loss curve, rewritten atomically after each epoch (and now, so that a path that cannot be written stops the run before it starts).
  const bool writesCsv = !options.lossCsv.empty() && writer;
  auto writeCsv = [&]() -> Status {
    if (!writesCsv) return okStatus();
    if (auto s = writeFileAtomic(options.lossCsv, lossCsv(history)); !s) return makeFileError(options.lossCsv, "cannot be written (the loss curve goes there): " + s.error().message);
    return okStatus();
  };
  if (auto s = writeCsv(); !s) return s.error();
  net->train();
  for (int epoch = firstEpoch; epoch <= options.epochs && sinceBest < options.patience; ++epoch) {
    const auto start = std::chrono::steady_clock::now();
    std::mt19937 rng(options.seed + static_cast<unsigned>(epoch));  // per epoch, so a resumed run shuffles the same
    std::sort(order.begin(), order.end());
    std::shuffle(order.begin(), order.end(), rng);
    // Each position's minibatch seed, drawn in order on every rank (one process draws the same ones).
    std::vector<unsigned> seeds(order.size());
    for (unsigned& seed : seeds) seed = static_cast<unsigned>(rng());
    auto totals = trainSteps(net, optimizer, reducer, train, *trainIn, spec, order, seeds, options, lossOf);
    if (!totals) return totals.error();
    std::vector<double> lossSum{totals->lossSum, totals->images};
    const double allreduceTime = totals->allreduceSeconds;
    const size_t steps = totals->steps;
    const double mine = lossSum[1];
    if (auto s = sumOverRanks(lossSum); !s) return s.error();
    EpochReport r;
    r.epoch = epoch;
    r.trainLoss = lossSum[0] / static_cast<double>(order.size());
    auto v = validationLoss();
    if (!v) return v.error();
    r.valLoss = *v;
    r.imagesPerSecond = mine / std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.allreduceSeconds = allreduceTime;
    r.steps = steps;
    r.allreduceFloats = reducer.floats();
    history.push_back(r);
    if (auto s = writeCsv(); !s) return s.error();
    if (progress) progress(r);
    if (r.valLoss < bestLoss || !best) {  // (!best: a NaN validation loss still leaves weights to return)
      bestLoss = std::min(bestLoss, r.valLoss);
      best = toSafeTensors(net);
      sinceBest = 0;
    } else {
      ++sinceBest;  // early stopping once this reaches the patience: the best weights are returned
    }
    if (!options.checkpointDir.empty() && writer) {
      const Checkpoint state{toSafeTensors(net), *best, epoch, bestLoss, sinceBest, history};
      if (auto s = state.write(options.checkpointDir); !s) return s.error();
      if (auto s = saveOptimizer(optimizer, Checkpoint::optimizerPath(options.checkpointDir)); !s) return s.error();
    }
    if (group && !options.checkpointDir.empty())
      if (auto s = group->barrier(); !s) return s.error();  // no rank runs ahead of a checkpoint being written
  }
  if (!options.lossPng.empty() && writer)
    if (auto s = writeLossCurvePng(history, options.lossPng); !s) return s.error();
  if (auto s = sameOnEveryRank(*best, group); !s) return s.error();
  if (auto s = finiteWeights(*best, history.size()); !s) return s.error();
  return std::move(*best);
}

}  // namespace ogsgg
