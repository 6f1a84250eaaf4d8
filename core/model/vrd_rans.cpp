#include "core/model/vrd_rans.h"

#include <stdexcept>

#include "core/scores/score_table.h"

namespace ogsgg {

using layers::Mat;
using layers::Vec;

Result<RansHead> RansHead::load(const SafeTensors& w, const ModelSpec& spec, const std::string& file) {
  const size_t V = static_cast<size_t>(spec.vectorDim), Sw = static_cast<size_t>(spec.semanticWidth), H = static_cast<size_t>(spec.hidden);
  const size_t S = static_cast<size_t>(spec.stateSize), P = spec.predicates.size(), C = static_cast<size_t>(spec.backbone.channels);
  const size_t in = static_cast<size_t>(spec.nonVisual()) + C;
  auto bn = [](const std::string& name, size_t n) {
    return std::vector<std::pair<std::string, std::vector<size_t>>>{
        {name + ".weight", {n}}, {name + ".bias", {n}}, {name + ".running_mean", {n}}, {name + ".running_var", {n}}};
  };
  std::vector<std::pair<std::string, std::vector<size_t>>> wanted{
      {"sem_fc1.weight", {Sw, 2 * V}}, {"sem_fc1.bias", {Sw}}, {"sem_fc2.weight", {Sw, Sw}}, {"sem_fc2.bias", {Sw}},
      {"score_fc.weight", {P, in}},    {"score_fc.bias", {P}}, {"it_fc1.weight", {H, in}},   {"it_fc1.bias", {H}},
      {"it_fc2.weight", {S, H}},       {"it_fc2.bias", {S}},   {"gru.weight_ih", {3 * S, S}}, {"gru.weight_hh", {3 * S, S}},
      {"gru.bias_ih", {3 * S}},        {"gru.bias_hh", {3 * S}}, {"deconv1.weight", {S, 128, 3, 3}}, {"deconv1.bias", {128}},
      {"deconv2.weight", {128, 32, 3, 3}}, {"deconv2.bias", {32}}, {"deconv3.weight", {32, 8, 3, 3}}, {"deconv3.bias", {8}},
      {"deconv4.weight", {8, 1, 3, 3}}, {"deconv4.bias", {1}}};
  for (const char* name : {"sem_bn1", "sem_bn2"}) for (auto& t : bn(name, Sw)) wanted.push_back(t);
  for (auto& t : bn("it_bn1", H)) wanted.push_back(t);
  for (auto& t : bn("it_bn2", S)) wanted.push_back(t);
  auto got = layers::tensors(w, wanted, file);
  if (!got) return got.error();
  const auto& t = *got;
  auto norm = [&](size_t at) { return layers::batchNorm(*t[at], *t[at + 1], *t[at + 2], *t[at + 3], spec.bnEps); };
  const layers::Affine semBn1 = norm(22), semBn2 = norm(26), itBn1 = norm(30), itBn2 = norm(34);
  const auto E = [](size_t n) { return static_cast<Eigen::Index>(n); };

  RansHead r;
  r.m_spec = spec;
  const Mat sem1 = layers::asMatrix(*t[0], E(Sw), E(2 * V));
  r.m_sem1s = sem1.leftCols(E(V));
  r.m_sem1o = sem1.rightCols(E(V));
  r.m_semB1 = layers::asVector(*t[1]);
  r.m_sem2 = layers::asMatrix(*t[2], E(Sw), E(Sw));
  r.m_semB2 = layers::asVector(*t[3]);
  layers::foldIntoInputs(r.m_sem2, r.m_semB2, 0, semBn1);
  // The semantic branch's last BatchNorm feeds score_fc and it_fc1 (columns after the mask vector).
  Mat score = layers::asMatrix(*t[4], E(P), E(in)), it1 = layers::asMatrix(*t[6], E(H), E(in));
  r.m_scoreB = layers::asVector(*t[5]);
  r.m_it1B = layers::asVector(*t[7]);
  layers::foldIntoInputs(score, r.m_scoreB, spec.maskDense, semBn2);
  layers::foldIntoInputs(it1, r.m_it1B, spec.maskDense, semBn2);
  const Eigen::Index nv = spec.nonVisual();
  r.m_scoreN = score.leftCols(nv);
  r.m_scoreV = score.rightCols(E(C));
  r.m_it1N = it1.leftCols(nv);
  r.m_it1V = it1.rightCols(E(C));
  r.m_it2 = layers::asMatrix(*t[8], E(S), E(H));
  r.m_it2B = layers::asVector(*t[9]);
  layers::foldIntoInputs(r.m_it2, r.m_it2B, 0, itBn1);
  r.m_gruI = layers::asMatrix(*t[10], E(3 * S), E(S));
  r.m_gruH = layers::asMatrix(*t[11], E(3 * S), E(S));
  r.m_gruBI = layers::asVector(*t[12]);
  r.m_gruBH = layers::asVector(*t[13]);
  layers::foldIntoInputs(r.m_gruI, r.m_gruBI, 0, itBn2);
  r.m_d1 = layers::convTransposeMatrix(*t[14], static_cast<int>(S), 128, 1);
  r.m_e1 = layers::expandBias(*t[15], 4);
  r.m_d2 = layers::convTransposeMatrix(*t[16], 128, 32, 2);
  r.m_e2 = layers::expandBias(*t[17], 16);
  r.m_d3 = layers::convTransposeMatrix(*t[18], 32, 8, 4);
  r.m_e3 = layers::expandBias(*t[19], 64);
  const Mat resize = layers::bilinearMatrix(16, kFeatureSide);
  r.m_d4 = resize * layers::convTransposeMatrix(*t[20], 8, 1, 8);
  r.m_e4 = resize * layers::expandBias(*t[21], 256);
  return r;
}

RansHead::PerObject RansHead::perObject(const Mat& vectors) const { return {m_sem1s * vectors, m_sem1o * vectors}; }

RansHead::PerImage RansHead::perImage(const FeatureMap& f) const {
  if (f.channels != m_spec.backbone.channels || f.data.size() != static_cast<size_t>(f.channels * kFeatureCells))
    throw std::invalid_argument("VRD-RANS: the feature map has " + std::to_string(f.channels) + " channels; the model expects " +
                                std::to_string(m_spec.backbone.channels));
  PerImage p;
  p.features = Eigen::Map<const layers::RowMajor>(f.data.data(), f.channels, kFeatureCells);
  const Vec mean = p.features.rowwise().mean();
  p.scoreVis0 = m_scoreV * mean;
  p.iterVis0 = m_it1V * mean;
  return p;
}

void RansHead::forward(const PerObject& objects, const PerImage& image, const Mat& maskVectors, int n, int r0, int count, Mat& scores) const {
  const Eigen::Index S = m_spec.stateSize, nv = m_spec.nonVisual();
  thread_local Mat semH, nonvis, scoreN, itN, x1, x2, gi, gh, h, a1, a2, a3, logits, vis;
  semH.resize(m_spec.semanticWidth, count);
  for (int k = 0; k < count; ++k) {
    const auto [s, o] = ScoreTable::pairOf(r0 + k, n);
    semH.col(k) = (objects.subject.col(s) + objects.object.col(o) + m_semB1).cwiseMax(0.f);
  }
  nonvis.resize(nv, count);
  nonvis.topRows(m_spec.maskDense) = maskVectors;
  nonvis.bottomRows(m_spec.semanticWidth).noalias() = m_sem2 * semH;
  nonvis.bottomRows(m_spec.semanticWidth) = (nonvis.bottomRows(m_spec.semanticWidth).colwise() + m_semB2).cwiseMax(0.f);
  scoreN.noalias() = m_scoreN * nonvis;
  scoreN.colwise() += m_scoreB;
  itN.noalias() = m_it1N * nonvis;
  itN.colwise() += m_it1B;
  scores = scoreN.colwise() + image.scoreVis0;  // score₀: the visual vector is the feature map's mean
  x1 = itN.colwise() + image.iterVis0;
  h.setZero(S, count);
  for (int it = 0; it < m_spec.iterations; ++it) {
    x1 = x1.cwiseMax(0.f);
    x2.noalias() = m_it2 * x1;
    x2 = (x2.colwise() + m_it2B).cwiseMax(0.f);
    gi.noalias() = m_gruI * x2;
    gi.colwise() += m_gruBI;
    gh.noalias() = m_gruH * h;
    gh.colwise() += m_gruBH;
    // GRU (torch's gate order r, z, n): n = tanh(i_n + r ⊙ h_n), h' = (1 − z) ⊙ n + z ⊙ h.
    const auto sigmoid = [](float v) { return 1.f / (1.f + std::exp(-v)); };
    const Mat r = (gi.topRows(S) + gh.topRows(S)).unaryExpr(sigmoid);
    const Mat z = (gi.middleRows(S, S) + gh.middleRows(S, S)).unaryExpr(sigmoid);
    const Mat cand = (gi.bottomRows(S).array() + r.array() * gh.bottomRows(S).array()).tanh().matrix();
    h = ((1.f - z.array()) * cand.array() + z.array() * h.array()).matrix();
    a1.noalias() = m_d1 * h;
    a1 = (a1.colwise() + m_e1).cwiseMax(0.f);
    a2.noalias() = m_d2 * a1;
    a2 = (a2.colwise() + m_e2).cwiseMax(0.f);
    a3.noalias() = m_d3 * a2;
    a3 = (a3.colwise() + m_e3).cwiseMax(0.f);
    logits.noalias() = m_d4 * a3;  // [100, count]: decoder output resized to 10×10
    logits.colwise() += m_e4;
    for (int k = 0; k < count; ++k) {
      auto col = logits.col(k);
      col = (col.array() - col.maxCoeff()).exp().matrix();
      col /= col.sum();
    }
    vis.noalias() = image.features * logits;  // [C, count]: attention-weighted sums of the cells
    scores += scoreN;
    scores.noalias() += m_scoreV * vis;
    if (it + 1 < m_spec.iterations) {
      x1 = itN;
      x1.noalias() += m_it1V * vis;
    }
  }
  scores /= static_cast<float>(m_spec.iterations + 1);
}

}  // namespace ogsgg
