#include "core/model/mask_branch.h"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <iterator>

#include "core/scores/score_table.h"
#include "core/model/box_mask.h"
#include "core/scene/scene_graph.h"

namespace ogsgg {

using layers::Mat;
using layers::Vec;

Result<MaskBranch> MaskBranch::load(const SafeTensors& w, const ModelSpec& spec, const std::string& file) {
  const size_t c1 = static_cast<size_t>(spec.maskChannels[0]), c2 = static_cast<size_t>(spec.maskChannels[1]), c3 = static_cast<size_t>(spec.maskChannels[2]);
  const size_t f = static_cast<size_t>(spec.maskFeature()), Md = static_cast<size_t>(spec.maskDense);
  auto c = layers::tensors(w, {{"conv1.weight", {c1, 2, 5, 5}}, {"conv1.bias", {c1}}, {"conv2.weight", {c2, c1, 5, 5}}, {"conv2.bias", {c2}},
                               {"conv3.weight", {c3, c2, 8, 8}}, {"conv3.bias", {c3}}, {"maskfc.weight", {Md, c3 * f * f}}, {"maskfc.bias", {Md}}},
                           file);
  if (!c) return c.error();
  const auto& t = *c;
  MaskBranch m;
  m.m_spec = spec;
  const Mat conv1 = layers::asMatrix(*t[0], static_cast<Eigen::Index>(c1), 50);  // [c1, 2·25]: channel 0 then channel 1
  m.m_c1a = conv1.leftCols(25);
  m.m_c1b = conv1.rightCols(25);
  m.m_b1 = layers::asVector(*t[1]);
  m.m_c2 = layers::permuteConvWeights(*t[2], static_cast<int>(c2), static_cast<int>(c1), 5);
  m.m_b2 = layers::asVector(*t[3]);
  m.m_c3 = layers::permuteConvWeights(*t[4], static_cast<int>(c3), static_cast<int>(c2), 8);
  m.m_b3 = layers::asVector(*t[5]);
  m.m_dense = layers::asMatrix(*t[6], static_cast<Eigen::Index>(Md), static_cast<Eigen::Index>(c3 * f * f));
  m.m_bDense = layers::asVector(*t[7]);
  m.m_relu1 = m.m_b1.cwiseMax(0.f);
  const int M2 = spec.maskSize / 2;
  m.m_constConv2 = m.conv2(m.m_relu1.replicate(1, M2 * M2));
  m.m_K = m.m_constConv2.colwise() + m.m_b2;
  m.m_reluK = m.m_K.cwiseMax(0.f);
  if (spec.maskFeature() == 1) m.m_base3 = m.m_c3 * Eigen::Map<const Vec>(m.m_reluK.data(), m.m_reluK.size()) + m.m_b3;
  return m;
}

Mat MaskBranch::conv2(const Mat& x) const {
  const int M2 = m_spec.maskSize / 2, M4 = m_spec.maskSize / 4, c1 = m_spec.maskChannels[0];
  Mat cols(c1 * 25, M4 * M4);
  layers::im2col(x.data(), c1, M2, M2, 5, 2, 2, cols, 0);
  return m_c2 * cols;
}

std::vector<int> MaskBranch::reachOf(const std::vector<int>& support) const {
  const int M2 = m_spec.maskSize / 2, M4 = m_spec.maskSize / 4;
  // Output (oy, ox) reads cells 2·oy − 2 … 2·oy + 2 in each direction.
  std::vector<char> reached(static_cast<size_t>(M4 * M4), 0);
  for (int cell : support) {
    const int cy = cell / M2, cx = cell % M2;
    for (int oy = std::max(0, (cy - 1) / 2); oy <= std::min(M4 - 1, (cy + 2) / 2); ++oy)
      for (int ox = std::max(0, (cx - 1) / 2); ox <= std::min(M4 - 1, (cx + 2) / 2); ++ox)
        if (std::abs(cy - 2 * oy) <= 2 && std::abs(cx - 2 * ox) <= 2) reached[static_cast<size_t>(oy * M4 + ox)] = 1;
  }
  std::vector<int> outputs;
  for (int o = 0; o < M4 * M4; ++o)
    if (reached[static_cast<size_t>(o)]) outputs.push_back(o);
  return outputs;
}

MaskBranch::PerObject MaskBranch::perObject(const std::vector<Box>& boxes, int width, int height) const {
  const int M = m_spec.maskSize, M2 = M / 2, M4 = M / 4;
  const int c1 = m_spec.maskChannels[0], c2 = m_spec.maskChannels[1];
  PerObject p;
  Mat cols(25, M2 * M2);
  std::vector<Mat> masked;  // per object and role, of the objects not yet through conv2: (U − c)·[R]
  size_t first = 0;         // the first of those objects
  Eigen::Index columns = 0;
  thread_local Mat cols2, y;
  // conv2 (no bias) of the pending masked maps in one product, at the outputs each reaches only (the others are
  // exactly zero), then their conv3 parts. A bound on the product's columns keeps its buffer small at large M.
  auto flush = [&] {
    cols2.resize(c1 * 25, columns);
    const size_t bytes = static_cast<size_t>(c1) * sizeof(float);
    Eigen::Index at = 0;
    for (size_t i = 0; i < masked.size(); ++i)
      for (int out : p.reach[first + i / 2]) {
        const int oy = out / M4, ox = out % M4;
        float* col = cols2.col(at++).data();
        for (int ky = 0; ky < 5; ++ky)
          for (int kx = 0; kx < 5; ++kx, col += c1) {
            const int cy = 2 * oy - 2 + ky, cx = 2 * ox - 2 + kx;
            if (cy >= 0 && cy < M2 && cx >= 0 && cx < M2) std::memcpy(col, masked[i].col(cy * M2 + cx).data(), bytes);
            else std::memset(col, 0, bytes);
          }
      }
    y.noalias() = m_c2 * cols2;
    at = 0;
    for (size_t i = 0; i < masked.size(); ++i) {
      const std::vector<int>& reach = p.reach[first + i / 2];
      Mat& conv2 = (i % 2 == 0 ? p.subjectConv2 : p.objectConv2).emplace_back(Mat::Zero(c2, M4 * M4));
      for (int out : reach) conv2.col(out) = y.col(at++);
      if (m_spec.maskFeature() != 1) continue;
      Mat c3 = Mat::Zero(m_c3.rows(), M4 * M4);
      for (int out : reach)
        c3.col(out).noalias() = m_c3.middleCols(static_cast<Eigen::Index>(out) * c2, c2) * ((conv2.col(out) + m_K.col(out)).cwiseMax(0.f) - m_reluK.col(out));
      (i % 2 == 0 ? p.subjectConv3Sum : p.objectConv3Sum).push_back(c3.rowwise().sum());
      (i % 2 == 0 ? p.subjectConv3 : p.objectConv3).push_back(std::move(c3));
    }
    masked.clear();
    first = p.reach.size();
    columns = 0;
  };
  for (const Box& b : boxes) {
    const std::vector<float> mask = boxMask(b, width, height, M);
    layers::im2col(mask.data(), 1, M, M, 5, 2, 2, cols, 0);
    // Support: conv1 outputs whose 5×5 window (stride 2, padding 2) holds a mask pixel. Outside it
    // both roles' conv1 outputs are exactly zero.
    std::vector<int> support;
    for (int cell = 0; cell < M2 * M2; ++cell)
      if (cols.col(cell).maxCoeff() > 0.f) support.push_back(cell);
    p.subject.push_back(m_c1a * cols);
    p.object.push_back(m_c1b * cols);
    for (const Mat* a : {&p.subject.back(), &p.object.back()}) {
      Mat& x = masked.emplace_back(Mat::Zero(a->rows(), a->cols()));
      for (int cell : support) x.col(cell) = (a->col(cell) + m_b1).cwiseMax(0.f) - m_relu1;
    }
    p.reach.push_back(reachOf(support));
    columns += 2 * static_cast<Eigen::Index>(p.reach.back().size());
    p.support.push_back(std::move(support));
    if (columns >= 512) flush();
  }
  if (!masked.empty()) flush();
  return p;
}

void MaskBranch::addOverlaps(const PerObject& objects, int n, int r0, int count, const std::vector<int>* columnOf, Mat& Y) const {
  const int M2 = m_spec.maskSize / 2, M4 = m_spec.maskSize / 4, c1 = m_spec.maskChannels[0];
  thread_local Mat D, Dt, Zt;
  thread_local std::vector<int> dOf[25], targetOf[25];  // per tap of conv2: the overlap vectors it carries, and where to
  size_t bound = 0;
  for (int k = 0; k < count; ++k) {
    const auto [s, o] = ScoreTable::pairOf(r0 + k, n);
    bound += std::min(objects.support[static_cast<size_t>(s)].size(), objects.support[static_cast<size_t>(o)].size());
  }
  D.resize(c1, static_cast<Eigen::Index>(bound));
  for (int t = 0; t < 25; ++t) dOf[t].clear(), targetOf[t].clear();
  Eigen::Index nd = 0;
  for (int k = 0; k < count; ++k) {
    const auto [s, o] = ScoreTable::pairOf(r0 + k, n);
    const std::vector<int>& rs = objects.support[static_cast<size_t>(s)];
    const std::vector<int>& ro = objects.support[static_cast<size_t>(o)];
    const Mat& A = objects.subject[static_cast<size_t>(s)];
    const Mat& B = objects.object[static_cast<size_t>(o)];
    // Cell by cell: both supports are sorted, so walk them together.
    for (size_t i = 0, j = 0; i < rs.size() && j < ro.size();) {
      if (rs[i] < ro[j]) { ++i; continue; }
      if (ro[j] < rs[i]) { ++j; continue; }
      const int cell = rs[i];
      ++i, ++j;
      auto d = D.col(nd);
      d = (A.col(cell) + B.col(cell) + m_b1).cwiseMax(0.f) - (A.col(cell) + m_b1).cwiseMax(0.f) - (B.col(cell) + m_b1).cwiseMax(0.f) + m_relu1;
      if (d.isZero(0.f)) continue;
      // Outputs whose window (5×5, stride 2, padding 2) covers this cell, and the tap it falls on.
      const int cy = cell / M2, cx = cell % M2;
      for (int oy = std::max(0, (cy - 1) / 2); oy <= std::min(M4 - 1, (cy + 2) / 2); ++oy) {
        const int ky = cy - (2 * oy - 2);
        if (ky < 0 || ky >= 5) continue;
        for (int ox = std::max(0, (cx - 1) / 2); ox <= std::min(M4 - 1, (cx + 2) / 2); ++ox) {
          const int kx = cx - (2 * ox - 2);
          if (kx < 0 || kx >= 5) continue;
          const size_t at = static_cast<size_t>(k) * static_cast<size_t>(M4 * M4) + static_cast<size_t>(oy * M4 + ox);
          dOf[ky * 5 + kx].push_back(static_cast<int>(nd));
          targetOf[ky * 5 + kx].push_back(columnOf ? (*columnOf)[at] : static_cast<int>(at));
        }
      }
      ++nd;
    }
  }
  for (int t = 0; t < 25; ++t) {
    const std::vector<int>& ds = dOf[t];
    if (ds.empty()) continue;
    Dt.resize(c1, static_cast<Eigen::Index>(ds.size()));
    for (size_t j = 0; j < ds.size(); ++j) Dt.col(static_cast<Eigen::Index>(j)) = D.col(ds[j]);
    Zt.noalias() = m_c2.middleCols(static_cast<Eigen::Index>(t) * c1, c1) * Dt;
    for (size_t j = 0; j < ds.size(); ++j) Y.col(targetOf[t][j]) += Zt.col(static_cast<Eigen::Index>(j));
  }
}

void MaskBranch::denseConv3(const PerObject& objects, int n, int r0, int count, Mat& y3) const {
  const int M4 = m_spec.maskSize / 4, c2 = m_spec.maskChannels[1];
  // conv3(ReLU(y)) = conv3(ReLU(K)) + Σ_p W3_p · (ReLU(y[p]) − ReLU(K[p])), and y[p] = K[p] + the subject's conv2 at p
  // where only the subject reaches p (the object's likewise): those terms are per object. Where both reach p, the
  // pair's own y[p] (both conv2 maps and the overlap term) replaces the two per-object terms.
  struct Shared {
    int pair, output;
  };
  thread_local std::vector<Shared> shared;  // the outputs both ends reach, pair by pair; column j of Y is shared[j]
  thread_local std::vector<int> firstShared, columnOf;
  thread_local Mat Y;
  shared.clear();
  firstShared.assign(static_cast<size_t>(count) + 1, 0);
  for (int k = 0; k < count; ++k) {
    const auto [s, o] = ScoreTable::pairOf(r0 + k, n);
    const std::vector<int>& rs = objects.reach[static_cast<size_t>(s)];
    const std::vector<int>& ro = objects.reach[static_cast<size_t>(o)];
    for (size_t i = 0, j = 0; i < rs.size() && j < ro.size();) {
      if (rs[i] < ro[j]) ++i;
      else if (ro[j] < rs[i]) ++j;
      else shared.push_back({k, rs[i]}), ++i, ++j;
    }
    firstShared[static_cast<size_t>(k) + 1] = static_cast<int>(shared.size());
  }
  Y.resize(c2, static_cast<Eigen::Index>(shared.size()));
  columnOf.assign(static_cast<size_t>(count) * static_cast<size_t>(M4 * M4), -1);
  for (size_t j = 0; j < shared.size(); ++j) {
    const auto [s, o] = ScoreTable::pairOf(r0 + shared[j].pair, n);
    const int p = shared[j].output;
    Y.col(static_cast<Eigen::Index>(j)) = objects.subjectConv2[static_cast<size_t>(s)].col(p) + objects.objectConv2[static_cast<size_t>(o)].col(p) + m_K.col(p);
    columnOf[static_cast<size_t>(shared[j].pair) * static_cast<size_t>(M4 * M4) + static_cast<size_t>(p)] = static_cast<int>(j);
  }
  // The overlap term reaches only outputs both ends reach: columns of Y.
  addOverlaps(objects, n, r0, count, &columnOf, Y);
  y3.resize(m_c3.rows(), count);
  for (int k = 0; k < count; ++k) {
    const auto [s, o] = ScoreTable::pairOf(r0 + k, n);
    const size_t si = static_cast<size_t>(s), oi = static_cast<size_t>(o);
    auto acc = y3.col(k);
    acc = m_base3 + objects.subjectConv3Sum[si] + objects.objectConv3Sum[oi];
    for (int j = firstShared[static_cast<size_t>(k)]; j < firstShared[static_cast<size_t>(k) + 1]; ++j) {
      const int p = shared[static_cast<size_t>(j)].output;
      acc.noalias() += m_c3.middleCols(static_cast<Eigen::Index>(p) * c2, c2) * (Y.col(j).cwiseMax(0.f) - m_reluK.col(p)) -
                       objects.subjectConv3[si].col(p) - objects.objectConv3[oi].col(p);
    }
    acc = acc.cwiseMax(0.f);
  }
}

void MaskBranch::forward(const PerObject& objects, int n, int r0, int count, Mat& out) const {
  const int M4 = m_spec.maskSize / 4, f = m_spec.maskFeature();
  const int c2 = m_spec.maskChannels[1], c3 = m_spec.maskChannels[2];
  // Buffers live per thread: at full size they are tens of MB, and fresh ones would page-fault every chunk.
  thread_local Mat y2, cols3, y3, flat;
  if (f == 1) {
    denseConv3(objects, n, r0, count, y3);
    out.noalias() = m_dense * y3;
    out = (out.colwise() + m_bDense).cwiseMax(0.f);
    return;
  }
  y2.resize(c2, count * M4 * M4);
  for (int k = 0; k < count; ++k) {
    const auto [s, o] = ScoreTable::pairOf(r0 + k, n);
    y2.middleCols(static_cast<Eigen::Index>(k) * M4 * M4, M4 * M4) =
        objects.subjectConv2[static_cast<size_t>(s)] + objects.objectConv2[static_cast<size_t>(o)] + m_constConv2;
  }
  addOverlaps(objects, n, r0, count, nullptr, y2);
  y2 = (y2.colwise() + m_b2).cwiseMax(0.f);
  cols3.resize(c2 * 64, count * f * f);
  for (int k = 0; k < count; ++k)
    layers::im2col(y2.data() + static_cast<Eigen::Index>(k) * M4 * M4 * c2, c2, M4, M4, 8, 1, 0, cols3, static_cast<Eigen::Index>(k) * f * f);
  y3.noalias() = m_c3 * cols3;  // [c3, count·f²]
  y3 = (y3.colwise() + m_b3).cwiseMax(0.f);
  flat.resize(c3 * f * f, count);
  for (int k = 0; k < count; ++k)
    for (int ch = 0; ch < c3; ++ch)
      for (int p = 0; p < f * f; ++p) flat(ch * f * f + p, k) = y3(ch, k * f * f + p);  // channel-major, as torch's flatten
  out.noalias() = m_dense * flat;
  out = (out.colwise() + m_bDense).cwiseMax(0.f);
}

}  // namespace ogsgg
