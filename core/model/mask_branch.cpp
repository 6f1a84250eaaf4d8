#include "core/model/mask_branch.h"

#include <algorithm>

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
  return m;
}

Mat MaskBranch::conv2(const Mat& x) const {
  const int M2 = m_spec.maskSize / 2, M4 = m_spec.maskSize / 4, c1 = m_spec.maskChannels[0];
  Mat cols(c1 * 25, M4 * M4);
  layers::im2col(x.data(), c1, M2, M2, 5, 2, 2, cols, 0);
  return m_c2 * cols;
}

MaskBranch::PerObject MaskBranch::perObject(const std::vector<Box>& boxes, int width, int height) const {
  const int M = m_spec.maskSize, M2 = M / 2;
  PerObject p;
  Mat cols(25, M2 * M2), masked;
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
    for (int role = 0; role < 2; ++role) {
      const Mat& a = role == 0 ? p.subject.back() : p.object.back();
      masked.setZero(a.rows(), a.cols());
      for (int cell : support) masked.col(cell) = (a.col(cell) + m_b1).cwiseMax(0.f) - m_relu1;
      (role == 0 ? p.subjectConv2 : p.objectConv2).push_back(conv2(masked));
    }
    p.support.push_back(std::move(support));
  }
  return p;
}

void MaskBranch::forward(const PerObject& objects, int n, int r0, int count, Mat& out) const {
  const int M2 = m_spec.maskSize / 2, M4 = m_spec.maskSize / 4, f = m_spec.maskFeature();
  const int c1 = m_spec.maskChannels[0], c2 = m_spec.maskChannels[1], c3 = m_spec.maskChannels[2];
  // Buffers live per thread: at full size they are tens of MB, and fresh ones would page-fault every chunk.
  thread_local Mat y2, cols3, y3, flat;
  thread_local Vec d;
  y2.resize(c2, count * M4 * M4);
  for (int k = 0; k < count; ++k) {
    const auto [s, o] = ScoreTable::pairOf(r0 + k, n);
    auto y = y2.middleCols(static_cast<Eigen::Index>(k) * M4 * M4, M4 * M4);
    y = objects.subjectConv2[static_cast<size_t>(s)] + objects.objectConv2[static_cast<size_t>(o)] + m_constConv2;
    // The overlap term, cell by cell: both supports are sorted, so walk them together.
    const std::vector<int>& rs = objects.support[static_cast<size_t>(s)];
    const std::vector<int>& ro = objects.support[static_cast<size_t>(o)];
    const Mat& A = objects.subject[static_cast<size_t>(s)];
    const Mat& B = objects.object[static_cast<size_t>(o)];
    for (size_t i = 0, j = 0; i < rs.size() && j < ro.size();) {
      if (rs[i] < ro[j]) { ++i; continue; }
      if (ro[j] < rs[i]) { ++j; continue; }
      const int cell = rs[i];
      ++i, ++j;
      d = (A.col(cell) + B.col(cell) + m_b1).cwiseMax(0.f) - (A.col(cell) + m_b1).cwiseMax(0.f) - (B.col(cell) + m_b1).cwiseMax(0.f) + m_relu1;
      if (d.isZero(0.f)) continue;
      // Outputs whose window (5×5, stride 2, padding 2) covers this cell, and the tap it falls on.
      const int cy = cell / M2, cx = cell % M2;
      for (int oy = std::max(0, (cy - 2 + 1) / 2); oy <= std::min(M4 - 1, (cy + 2) / 2); ++oy) {
        const int ky = cy - (2 * oy - 2);
        if (ky < 0 || ky >= 5) continue;
        for (int ox = std::max(0, (cx - 2 + 1) / 2); ox <= std::min(M4 - 1, (cx + 2) / 2); ++ox) {
          const int kx = cx - (2 * ox - 2);
          if (kx < 0 || kx >= 5) continue;
          y.col(oy * M4 + ox).noalias() += m_c2.middleCols(static_cast<Eigen::Index>(ky * 5 + kx) * c1, c1) * d;
        }
      }
    }
  }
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
