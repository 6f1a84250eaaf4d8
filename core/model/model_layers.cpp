#include "core/model/model_layers.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace ogsgg::layers {

Mat asMatrix(const Tensor& t, Eigen::Index rows, Eigen::Index cols) { return Eigen::Map<const RowMajor>(t.data.data(), rows, cols); }
Vec asVector(const Tensor& t) { return Eigen::Map<const Vec>(t.data.data(), static_cast<Eigen::Index>(t.data.size())); }

Result<std::vector<const Tensor*>> tensors(const SafeTensors& w, const std::vector<std::pair<std::string, std::vector<size_t>>>& wanted,
                                           const std::string& file) {
  std::vector<const Tensor*> out;
  for (const auto& [name, shape] : wanted) {
    auto got = w.get(name, shape, file);
    if (!got) return got.error();
    out.push_back(*got);
  }
  return out;
}

void im2col(const float* in, int C, int H, int W, int k, int s, int p, Mat& out, Eigen::Index at) {
  const int Ho = (H + 2 * p - k) / s + 1, Wo = (W + 2 * p - k) / s + 1;
  const size_t bytes = static_cast<size_t>(C) * sizeof(float);
  for (int oy = 0; oy < Ho; ++oy)
    for (int ox = 0; ox < Wo; ++ox) {
      float* col = out.col(at + oy * Wo + ox).data();
      if (C == 1) {  // one channel (the box masks): a call to memcpy per value would cost more than the copy
        for (int ky = 0; ky < k; ++ky) {
          const int y = oy * s - p + ky;
          for (int kx = 0; kx < k; ++kx) {
            const int x = ox * s - p + kx;
            *col++ = y >= 0 && y < H && x >= 0 && x < W ? in[y * W + x] : 0.f;
          }
        }
        continue;
      }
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

Mat permuteConvWeights(const Tensor& t, int out, int C, int k) {
  Mat w(out, C * k * k);
  for (int o = 0; o < out; ++o)
    for (int c = 0; c < C; ++c)
      for (int tap = 0; tap < k * k; ++tap)
        w(o, tap * C + c) = t.data[(static_cast<size_t>(o) * static_cast<size_t>(C) + static_cast<size_t>(c)) * static_cast<size_t>(k * k) + static_cast<size_t>(tap)];
  return w;
}

Affine batchNorm(const Tensor& gamma, const Tensor& beta, const Tensor& mean, const Tensor& var, float eps) {
  Affine f;
  f.a = asVector(gamma).array() / (asVector(var).array() + eps).sqrt();
  f.b = asVector(beta).array() - asVector(mean).array() * f.a.array();
  return f;
}

void foldIntoInputs(Mat& W, Vec& c, Eigen::Index at, const Affine& bn) {
  const Eigen::Index n = bn.a.size();
  c += W.middleCols(at, n) * bn.b;
  W.middleCols(at, n) = W.middleCols(at, n) * bn.a.asDiagonal();
}

Mat convTransposeMatrix(const Tensor& weight, int cin, int cout, int side) {
  const int out = 2 * side;
  Mat m = Mat::Zero(cout * out * out, cin * side * side);
  for (int ci = 0; ci < cin; ++ci)
    for (int iy = 0; iy < side; ++iy)
      for (int ix = 0; ix < side; ++ix)
        for (int co = 0; co < cout; ++co)
          for (int ky = 0; ky < 3; ++ky)
            for (int kx = 0; kx < 3; ++kx) {
              const int oy = iy * 2 - 1 + ky, ox = ix * 2 - 1 + kx;  // stride 2, padding 1
              if (oy < 0 || oy >= out || ox < 0 || ox >= out) continue;
              const size_t wi = ((static_cast<size_t>(ci) * static_cast<size_t>(cout) + static_cast<size_t>(co)) * 3 + static_cast<size_t>(ky)) * 3 + static_cast<size_t>(kx);
              m((co * out + oy) * out + ox, (ci * side + iy) * side + ix) += weight.data[wi];
            }
  return m;
}

Vec expandBias(const Tensor& bias, int cells) {
  Vec v(static_cast<Eigen::Index>(bias.data.size()) * cells);
  for (size_t c = 0; c < bias.data.size(); ++c) v.segment(static_cast<Eigen::Index>(c) * cells, cells).setConstant(bias.data[c]);
  return v;
}

Mat bilinearMatrix(int from, int to) {
  // One axis: source coordinate (d + 0.5)·from/to − 0.5, clamped at 0, between two neighbours.
  Mat axis = Mat::Zero(to, from);
  const double scale = static_cast<double>(from) / to;
  for (int d = 0; d < to; ++d) {
    const double src = std::max(0.0, (d + 0.5) * scale - 0.5);
    const int i0 = std::min(static_cast<int>(src), from - 1), i1 = std::min(i0 + 1, from - 1);
    const double l1 = src - i0;
    axis(d, i0) += static_cast<float>(1 - l1);
    axis(d, i1) += static_cast<float>(l1);
  }
  Mat m(to * to, from * from);
  for (int y = 0; y < to; ++y)
    for (int x = 0; x < to; ++x)
      for (int sy = 0; sy < from; ++sy)
        for (int sx = 0; sx < from; ++sx) m(y * to + x, sy * from + sx) = axis(y, sy) * axis(x, sx);
  return m;
}

}  // namespace ogsgg::layers
