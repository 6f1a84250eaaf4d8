#include "core/model/scene_graph_model.h"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "core/model/mask_branch.h"
#include "core/model/model_layers.h"
#include "core/model/vrd_rans.h"
#include "core/util/text.h"

namespace ogsgg {

using layers::Mat;
using layers::Vec;

struct SceneGraphModel::Impl {
  // Simple models: the fused dense split by input (subject vector, object vector, mask vector), then
  // the output dense with the BatchNorm folded in.
  Mat w1s, w1o, w1m, w2;
  Vec b1, b2;
  std::optional<MaskBranch> mask;
  std::optional<RansHead> rans;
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
  if (spec->hasMask()) {
    auto mask = MaskBranch::load(w, *spec, name);
    if (!mask) return mask.error();
    I.mask = std::move(mask).value();
  }
  if (spec->rans()) {
    auto head = RansHead::load(w, *spec, name);
    if (!head) return head.error();
    I.rans = std::move(head).value();
    return m;
  }
  const size_t V = static_cast<size_t>(spec->vectorDim), Hd = static_cast<size_t>(spec->hidden), P = spec->predicates.size();
  const size_t Md = spec->positional() ? static_cast<size_t>(spec->maskDense) : 0;
  auto t = layers::tensors(w, {{"fc1.weight", {Hd, 2 * V + Md}}, {"fc1.bias", {Hd}}, {"bn1.weight", {Hd}}, {"bn1.bias", {Hd}},
                               {"bn1.running_mean", {Hd}}, {"bn1.running_var", {Hd}}, {"fc2.weight", {P, Hd}}, {"fc2.bias", {P}}},
                           name);
  if (!t) return t.error();
  const auto E = [](size_t n) { return static_cast<Eigen::Index>(n); };
  const Mat w1 = layers::asMatrix(*(*t)[0], E(Hd), E(2 * V + Md));
  I.w1s = w1.leftCols(E(V));
  I.w1o = w1.middleCols(E(V), E(V));
  if (Md) I.w1m = w1.rightCols(E(Md));
  I.b1 = layers::asVector(*(*t)[1]);
  I.w2 = layers::asMatrix(*(*t)[6], E(P), E(Hd));
  I.b2 = layers::asVector(*(*t)[7]);
  layers::foldIntoInputs(I.w2, I.b2, 0, layers::batchNorm(*(*t)[2], *(*t)[3], *(*t)[4], *(*t)[5], spec->bnEps));
  return m;
}

ScoreTable SceneGraphModel::predict(const std::vector<std::vector<float>>& vectors, const std::vector<Box>& boxes, int width, int height,
                                    const RunOptions& run) const {
  return predict(vectors, boxes, width, height, nullptr, run);
}

ScoreTable SceneGraphModel::predict(const std::vector<std::vector<float>>& vectors, const std::vector<Box>& boxes, int width, int height,
                                    const FeatureMap* features, const RunOptions& run) const {
  const Impl& I = *m_impl;
  const int n = static_cast<int>(vectors.size());
  const int P = static_cast<int>(m_spec.predicates.size());
  ScoreTable out(n, P, 0.f);
  if (n < 2) return out;
  if (m_spec.rans() && !features) throw std::invalid_argument("VRD-RANS needs the image's feature map");
  const Eigen::Index V = m_spec.vectorDim;
  Mat S(V, n);
  for (int i = 0; i < n; ++i) S.col(i) = Eigen::Map<const Vec>(vectors[static_cast<size_t>(i)].data(), V);
  // Per object and per image, once.
  Mat A, B;
  if (!m_spec.rans()) {
    A = I.w1s * S;
    B = I.w1o * S;
  }
  const MaskBranch::PerObject masks = I.mask ? I.mask->perObject(boxes, width, height) : MaskBranch::PerObject{};
  const RansHead::PerObject sem = I.rans ? I.rans->perObject(S) : RansHead::PerObject{};
  const RansHead::PerImage image = I.rans ? I.rans->perImage(*features) : RansHead::PerImage{};

  const int rows = n * (n - 1);
  // Pairs per task and per mask-branch piece, measured best on this 2-core machine. With M > 32 the branch's im2col
  // buffers grow with the piece (tens of MB at full size: larger pieces fall out of the caches); at M = 32 it has none.
  const int maskPiece = m_spec.hasMask() && m_spec.maskFeature() == 1 ? 32 : 8;
  const int chunk = m_spec.rans() ? 24 : m_spec.hasMask() ? maskPiece : 256;
  const size_t chunks = static_cast<size_t>((rows + chunk - 1) / chunk);
  parallelFor(chunks, run, [&](size_t c) {
    const int r0 = static_cast<int>(c) * chunk, r1 = std::min(rows, r0 + chunk), count = r1 - r0;
    thread_local Mat H, maskVec, piece, Y;
    if (I.mask) {
      // The mask branch in pieces, the rest of VRD-RANS on the whole chunk.
      maskVec.resize(m_spec.maskDense, count);
      for (int p0 = 0; p0 < count; p0 += maskPiece) {
        const int len = std::min(maskPiece, count - p0);
        I.mask->forward(masks, n, r0 + p0, len, piece);
        maskVec.middleCols(p0, len) = piece;
      }
    }
    if (I.rans) {
      I.rans->forward(sem, image, maskVec, n, r0, count, Y);
    } else {
      if (I.mask) H.noalias() = I.w1m * maskVec;
      else H.setZero(I.b1.size(), count);
      for (int k = 0; k < count; ++k) {
        const auto [s, o] = ScoreTable::pairOf(r0 + k, n);
        H.col(k) = (H.col(k) + A.col(s) + B.col(o) + I.b1).cwiseMax(0.f);
      }
      Y.noalias() = I.w2 * H;  // [P, count]
      Y.colwise() += I.b2;
    }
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
  if (!missing.empty())
    return makeError("image " + printable(image.id, 80) + ": the word vectors have no vector for the class(es) " + printable(join(missing, ", "), 300));
  return out;
}

}  // namespace ogsgg
