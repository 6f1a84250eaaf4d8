#include "core/model/scene_graph_model.h"

#include <algorithm>
#include <cstring>

#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include "core/model/box_mask.h"
#include "core/util/text.h"

namespace ogsgg {
namespace {

using Mat = Eigen::MatrixXf;
using Vec = Eigen::VectorXf;
using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

Mat asMatrix(const Tensor& t, Eigen::Index rows, Eigen::Index cols) {
  return Eigen::Map<const RowMajor>(t.data.data(), rows, cols);  // PyTorch weights are [out, in] row-major
}
Vec asVector(const Tensor& t) { return Eigen::Map<const Vec>(t.data.data(), static_cast<Eigen::Index>(t.data.size())); }

// im2col of a C × (H·W) feature map (column = one pixel, its C channels contiguous) for a k×k kernel,
// stride s, padding p. Rows are ordered (ky·k + kx)·C + c, so each kernel tap copies C contiguous
// floats; weights are permuted to match at load (permuteConvWeights). Writes `out` from column `at`.
void im2col(const float* in, int C, int H, int W, int k, int s, int p, Mat& out, Eigen::Index at) {
  const int Ho = (H + 2 * p - k) / s + 1, Wo = (W + 2 * p - k) / s + 1;
  const size_t bytes = static_cast<size_t>(C) * sizeof(float);
  for (int oy = 0; oy < Ho; ++oy)
    for (int ox = 0; ox < Wo; ++ox) {
      float* col = out.col(at + oy * Wo + ox).data();
      for (int ky = 0; ky < k; ++ky) {
        const int y = oy * s - p + ky;
        for (int kx = 0; kx < k; ++kx, col += C) {
          const int x = ox * s - p + kx;
          if (y >= 0 && y < H && x >= 0 && x < W) std::memcpy(col, in + static_cast<size_t>(y * W + x) * static_cast<size_t>(C), bytes);
          else std::memset(col, 0, bytes);
        }
      }
    }
}

// PyTorch's conv weight [out, C, k, k] as a matrix whose columns follow im2col's (ky·k + kx)·C + c.
Mat permuteConvWeights(const Tensor& t, int out, int C, int k) {
  Mat w(out, C * k * k);
  for (int o = 0; o < out; ++o)
    for (int c = 0; c < C; ++c)
      for (int tap = 0; tap < k * k; ++tap)
        w(o, tap * C + c) = t.data[(static_cast<size_t>(o) * static_cast<size_t>(C) + static_cast<size_t>(c)) * static_cast<size_t>(k * k) + static_cast<size_t>(tap)];
  return w;
}

}  // namespace

Status ModelSpec::check() const {
  if (architecture != "simple-semantic" && architecture != "simple-semantic-positional")
    return makeError("architecture \"" + architecture + "\" is not one of simple-semantic, simple-semantic-positional");
  if (vectorDim < 1 || hidden < 1 || predicates.empty()) return makeError("vector_dim, hidden and predicates must be given");
  if (positional() && (maskSize % 4 != 0 || maskFeature() < 1))
    return makeError("mask_size " + std::to_string(maskSize) + " must be a multiple of 4 and at least 32");
  return okStatus();
}

std::string ModelSpec::toJson() const {
  nlohmann::json j{{"architecture", architecture}, {"vector_dim", vectorDim}, {"hidden", hidden}, {"predicates", predicates},
                   {"bn_eps", bnEps}, {"vectors", vectors}};
  if (positional()) {
    j["mask_size"] = maskSize;
    j["mask_channels"] = maskChannels;
    j["mask_dense"] = maskDense;
  }
  return j.dump();
}

Result<ModelSpec> ModelSpec::fromJson(const std::string& text, const std::string& file) {
  ModelSpec s;
  try {
    const auto j = nlohmann::json::parse(text);
    s.architecture = j.at("architecture").get<std::string>();
    s.vectorDim = j.at("vector_dim").get<int>();
    s.hidden = j.at("hidden").get<int>();
    s.predicates = j.at("predicates").get<std::vector<std::string>>();
    s.bnEps = j.value("bn_eps", 1e-5f);
    s.vectors = j.value("vectors", "");
    if (j.contains("mask_size")) s.maskSize = j["mask_size"].get<int>();
    if (j.contains("mask_channels")) s.maskChannels = j["mask_channels"].get<std::array<int, 3>>();
    if (j.contains("mask_dense")) s.maskDense = j["mask_dense"].get<int>();
  } catch (const std::exception& e) {
    return makeFileError(file, std::string("has no readable model header (__metadata__.ogsgg): ") + e.what());
  }
  if (auto st = s.check(); !st) return makeFileError(file, st.error().message);
  return s;
}

struct SceneGraphModel::Impl {
  // Layer 1 split by input: subject vector, object vector, mask vector (semantic-positional).
  Mat w1s, w1o, w1m;
  Vec b1;
  Mat w2;  // BatchNorm folded in
  Vec b2;
  // Mask branch.
  Mat c1a, c1b;  // conv1 weights of the subject / object channel: [c1, 25]
  Vec cb1;
  Mat c2, c3, wm;
  Vec cb2, cb3, bm;
};

SceneGraphModel::SceneGraphModel(SceneGraphModel&&) noexcept = default;
SceneGraphModel& SceneGraphModel::operator=(SceneGraphModel&&) noexcept = default;
SceneGraphModel::~SceneGraphModel() = default;

Result<SceneGraphModel> SceneGraphModel::load(const std::string& path) {
  auto st = SafeTensors::read(path);
  if (!st) return st.error();
  return fromTensors(*st, path);
}

Result<SceneGraphModel> SceneGraphModel::fromTensors(const SafeTensors& w, const std::string& name) {
  auto meta = w.metadata.find("ogsgg");
  if (meta == w.metadata.end()) return makeFileError(name, "has no OG-SGG model header (__metadata__.ogsgg): not a weights file of this program");
  auto spec = ModelSpec::fromJson(meta->second, name);
  if (!spec) return spec.error();
  SceneGraphModel m;
  m.m_spec = *spec;
  m.m_impl = std::make_unique<Impl>();
  Impl& I = *m.m_impl;
  const size_t V = static_cast<size_t>(spec->vectorDim), Hd = static_cast<size_t>(spec->hidden), P = spec->predicates.size();
  const size_t Md = spec->positional() ? static_cast<size_t>(spec->maskDense) : 0;
  std::vector<const Tensor*> t;
  for (auto [n, shape] : std::vector<std::pair<std::string, std::vector<size_t>>>{
           {"fc1.weight", {Hd, 2 * V + Md}}, {"fc1.bias", {Hd}}, {"bn1.weight", {Hd}}, {"bn1.bias", {Hd}},
           {"bn1.running_mean", {Hd}}, {"bn1.running_var", {Hd}}, {"fc2.weight", {P, Hd}}, {"fc2.bias", {P}}}) {
    auto got = w.get(n, shape, name);
    if (!got) return got.error();
    t.push_back(*got);
  }
  const Mat w1 = asMatrix(*t[0], static_cast<Eigen::Index>(Hd), static_cast<Eigen::Index>(2 * V + Md));
  I.w1s = w1.leftCols(static_cast<Eigen::Index>(V));
  I.w1o = w1.middleCols(static_cast<Eigen::Index>(V), static_cast<Eigen::Index>(V));
  if (Md) I.w1m = w1.rightCols(static_cast<Eigen::Index>(Md));
  I.b1 = asVector(*t[1]);
  // BN(h) = a ⊙ h + b with a = γ / sqrt(var + ε), b = β − μ a; then fc2(BN(h)) = (W2 diag(a)) h + (W2 b + c).
  const Vec gamma = asVector(*t[2]), beta = asVector(*t[3]), mean = asVector(*t[4]), var = asVector(*t[5]);
  const Vec a = gamma.array() / (var.array() + spec->bnEps).sqrt();
  const Vec b = beta.array() - mean.array() * a.array();
  const Mat w2 = asMatrix(*t[6], static_cast<Eigen::Index>(P), static_cast<Eigen::Index>(Hd));
  I.w2 = w2 * a.asDiagonal();
  I.b2 = w2 * b + asVector(*t[7]);
  if (spec->positional()) {
    const size_t c1 = static_cast<size_t>(spec->maskChannels[0]), c2 = static_cast<size_t>(spec->maskChannels[1]), c3 = static_cast<size_t>(spec->maskChannels[2]);
    const size_t f = static_cast<size_t>(spec->maskFeature());
    std::vector<const Tensor*> c;
    for (auto [n, shape] : std::vector<std::pair<std::string, std::vector<size_t>>>{
             {"conv1.weight", {c1, 2, 5, 5}}, {"conv1.bias", {c1}}, {"conv2.weight", {c2, c1, 5, 5}}, {"conv2.bias", {c2}},
             {"conv3.weight", {c3, c2, 8, 8}}, {"conv3.bias", {c3}}, {"maskfc.weight", {Md, c3 * f * f}}, {"maskfc.bias", {Md}}}) {
      auto got = w.get(n, shape, name);
      if (!got) return got.error();
      c.push_back(*got);
    }
    const Mat conv1 = asMatrix(*c[0], static_cast<Eigen::Index>(c1), 50);  // [c1, 2·25]: channel 0 then channel 1
    I.c1a = conv1.leftCols(25);
    I.c1b = conv1.rightCols(25);
    I.cb1 = asVector(*c[1]);
    I.c2 = permuteConvWeights(*c[2], static_cast<int>(c2), static_cast<int>(c1), 5);
    I.cb2 = asVector(*c[3]);
    I.c3 = permuteConvWeights(*c[4], static_cast<int>(c3), static_cast<int>(c2), 8);
    I.cb3 = asVector(*c[5]);
    I.wm = asMatrix(*c[6], static_cast<Eigen::Index>(Md), static_cast<Eigen::Index>(c3 * f * f));
    I.bm = asVector(*c[7]);
  }
  return m;
}

ScoreTable SceneGraphModel::predict(const std::vector<std::vector<float>>& vectors, const std::vector<Box>& boxes, int width, int height,
                                    const RunOptions& run) const {
  const Impl& I = *m_impl;
  const int n = static_cast<int>(vectors.size());
  const int P = static_cast<int>(m_spec.predicates.size());
  ScoreTable out(n, P, 0.f);
  if (n < 2) return out;
  const Eigen::Index V = m_spec.vectorDim;
  Mat S(V, n);
  for (int i = 0; i < n; ++i) S.col(i) = Eigen::Map<const Vec>(vectors[static_cast<size_t>(i)].data(), V);
  const Mat A = I.w1s * S, B = I.w1o * S;  // per object, once

  // Mask branch, per object: conv1 of the object's mask with the subject and with the object channel.
  const int M = m_spec.maskSize, M2 = M / 2, M4 = M / 4, f = m_spec.maskFeature();
  const int c1 = m_spec.maskChannels[0], c2 = m_spec.maskChannels[1], c3 = m_spec.maskChannels[2];
  std::vector<Mat> subj(static_cast<size_t>(n)), obj(static_cast<size_t>(n));
  if (m_spec.positional()) {
    Mat cols(25, M2 * M2);
    for (int i = 0; i < n; ++i) {
      const std::vector<float> mask = boxMask(boxes[static_cast<size_t>(i)], width, height, M);
      im2col(mask.data(), 1, M, M, 5, 2, 2, cols, 0);
      subj[static_cast<size_t>(i)] = I.c1a * cols;  // [c1, M2²]
      obj[static_cast<size_t>(i)] = I.c1b * cols;
    }
  }
  const int rows = n * (n - 1);
  const int chunk = m_spec.positional() ? 8 : 256;
  const size_t chunks = static_cast<size_t>((rows + chunk - 1) / chunk);
  parallelFor(chunks, run, [&](size_t c) {
    const int r0 = static_cast<int>(c) * chunk, r1 = std::min(rows, r0 + chunk), count = r1 - r0;
    // Buffers live per thread: at full size they are tens of MB, and fresh ones would page-fault every chunk.
    thread_local Mat H, cols2, x1, y2, cols3, y3, flat, maskVec;
    H.resize(I.b1.size(), count);
    if (m_spec.positional()) {
      // conv1 (summed per pair) -> conv2 -> conv3 -> dense, batched over the chunk's pairs.
      cols2.resize(c1 * 25, count * M4 * M4);
      for (int k = 0; k < count; ++k) {
        const auto [s, o] = ScoreTable::pairOf(r0 + k, n);
        x1.noalias() = subj[static_cast<size_t>(s)] + obj[static_cast<size_t>(o)];
        x1 = (x1.colwise() + I.cb1).cwiseMax(0.f);
        im2col(x1.data(), c1, M2, M2, 5, 2, 2, cols2, static_cast<Eigen::Index>(k) * M4 * M4);
      }
      y2.noalias() = I.c2 * cols2;  // [c2, count·M4²]
      y2 = (y2.colwise() + I.cb2).cwiseMax(0.f);
      cols3.resize(c2 * 64, count * f * f);
      for (int k = 0; k < count; ++k) im2col(y2.data() + static_cast<Eigen::Index>(k) * M4 * M4 * c2, c2, M4, M4, 8, 1, 0, cols3, static_cast<Eigen::Index>(k) * f * f);
      y3.noalias() = I.c3 * cols3;  // [c3, count·f²]
      y3 = (y3.colwise() + I.cb3).cwiseMax(0.f);
      flat.resize(c3 * f * f, count);
      for (int k = 0; k < count; ++k)
        for (int ch = 0; ch < c3; ++ch)
          for (int p = 0; p < f * f; ++p) flat(ch * f * f + p, k) = y3(ch, k * f * f + p);  // channel-major, as torch's flatten
      maskVec.noalias() = I.wm * flat;
      maskVec = (maskVec.colwise() + I.bm).cwiseMax(0.f);
      H.noalias() = I.w1m * maskVec;
    } else {
      H.setZero();
    }
    for (int k = 0; k < count; ++k) {
      const auto [s, o] = ScoreTable::pairOf(r0 + k, n);
      H.col(k) = (H.col(k) + A.col(s) + B.col(o) + I.b1).cwiseMax(0.f);
    }
    thread_local Mat Y;
    Y.noalias() = I.w2 * H;  // [P, count]
    Y.colwise() += I.b2;
    for (int k = 0; k < count; ++k)
      for (int p = 0; p < P; ++p) out.at(r0 + k, p) = Y(p, k);
  });
  return out;
}

Result<std::vector<std::vector<float>>> classVectors(const SceneGraph& image, const std::vector<std::string>& classNames,
                                                      const SemanticVectors& vectors) {
  std::vector<std::vector<float>> out;
  std::vector<std::string> missing;
  for (const SceneObject& o : image.objects) {
    const std::string& name = classNames.at(static_cast<size_t>(o.cls));
    auto v = vectors.lookup(name, true);
    if (!v.found() && std::find(missing.begin(), missing.end(), name) == missing.end()) missing.push_back(name);
    out.push_back(std::move(v.vector));
  }
  if (!missing.empty()) return makeError("the word vectors have no vector for the class(es) " + join(missing, ", "));
  return out;
}

}  // namespace ogsgg
