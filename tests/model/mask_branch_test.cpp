// The mask branch's fast paths (per-object conv1 and conv2, sparse conv2, the overlap term, and at M = 32 the dense
// conv3 split into per-object and shared-output parts) against the branch written out as plain loops from its
// definition: conv 5×5/2 → conv 5×5/2 → conv 8×8 valid → dense, each with ReLU, on the two boxes' masks.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "core/model/box_mask.h"
#include "core/model/mask_branch.h"
#include "core/scores/score_table.h"

namespace ogsgg {
namespace {

struct Weights {
  SafeTensors st;
  ModelSpec spec;
};

Tensor randomTensor(std::vector<size_t> shape, std::mt19937& rng, float scale) {
  Tensor t;
  t.shape = std::move(shape);
  std::normal_distribution<float> n(0.f, scale);
  t.data.resize(t.numel());
  for (float& v : t.data) v = n(rng);
  return t;
}

Weights randomWeights(int M, std::array<int, 3> c, int dense, unsigned seed) {
  std::mt19937 rng(seed);
  Weights w;
  w.spec.architecture = "simple-semantic-positional";
  w.spec.maskSize = M;
  w.spec.maskChannels = c;
  w.spec.maskDense = dense;
  const size_t c1 = static_cast<size_t>(c[0]), c2 = static_cast<size_t>(c[1]), c3 = static_cast<size_t>(c[2]);
  const size_t f = static_cast<size_t>(w.spec.maskFeature());
  // Biases of both signs and of the size of the products, so that every ReLU cuts somewhere.
  w.st.tensors["conv1.weight"] = randomTensor({c1, 2, 5, 5}, rng, 0.3f);
  w.st.tensors["conv1.bias"] = randomTensor({c1}, rng, 0.8f);
  w.st.tensors["conv2.weight"] = randomTensor({c2, c1, 5, 5}, rng, 0.15f);
  w.st.tensors["conv2.bias"] = randomTensor({c2}, rng, 0.5f);
  w.st.tensors["conv3.weight"] = randomTensor({c3, c2, 8, 8}, rng, 0.05f);
  w.st.tensors["conv3.bias"] = randomTensor({c3}, rng, 0.3f);
  w.st.tensors["maskfc.weight"] = randomTensor({static_cast<size_t>(dense), c3 * f * f}, rng, 0.2f);
  w.st.tensors["maskfc.bias"] = randomTensor({static_cast<size_t>(dense)}, rng, 0.2f);
  return w;
}

/** [C, S, S] → [Co, So, So]: out[o][y][x] = b[o] + Σ w[o][c][ky][kx] · in[c][s·y − p + ky][s·x − p + kx], then ReLU. */
std::vector<float> convRelu(const std::vector<float>& in, int C, int S, const Tensor& w, const Tensor& b, int k, int s, int p) {
  const int Co = static_cast<int>(w.shape[0]), So = (S + 2 * p - k) / s + 1;
  std::vector<float> out(static_cast<size_t>(Co * So * So));
  for (int o = 0; o < Co; ++o)
    for (int y = 0; y < So; ++y)
      for (int x = 0; x < So; ++x) {
        double sum = b.data[static_cast<size_t>(o)];
        for (int c = 0; c < C; ++c)
          for (int ky = 0; ky < k; ++ky)
            for (int kx = 0; kx < k; ++kx) {
              const int iy = s * y - p + ky, ix = s * x - p + kx;
              if (iy < 0 || iy >= S || ix < 0 || ix >= S) continue;
              sum += static_cast<double>(w.data[static_cast<size_t>(((o * C + c) * k + ky) * k + kx)]) * in[static_cast<size_t>((c * S + iy) * S + ix)];
            }
        out[static_cast<size_t>((o * So + y) * So + x)] = static_cast<float>(std::max(0.0, sum));
      }
  return out;
}

std::vector<float> plainBranch(const Weights& w, const Box& subject, const Box& object, int W, int H) {
  const auto& t = w.st.tensors;
  const int M = w.spec.maskSize;
  std::vector<float> in = boxMask(subject, W, H, M);
  const std::vector<float> o = boxMask(object, W, H, M);
  in.insert(in.end(), o.begin(), o.end());
  const auto& c = w.spec.maskChannels;
  const std::vector<float> y1 = convRelu(in, 2, M, t.at("conv1.weight"), t.at("conv1.bias"), 5, 2, 2);
  const std::vector<float> y2 = convRelu(y1, c[0], M / 2, t.at("conv2.weight"), t.at("conv2.bias"), 5, 2, 2);
  const std::vector<float> y3 = convRelu(y2, c[1], M / 4, t.at("conv3.weight"), t.at("conv3.bias"), 8, 1, 0);  // channel-major, as flatten
  const Tensor& fc = t.at("maskfc.weight");
  const Tensor& fb = t.at("maskfc.bias");
  std::vector<float> out(fc.shape[0]);
  for (size_t r = 0; r < fc.shape[0]; ++r) {
    double sum = fb.data[r];
    for (size_t k = 0; k < fc.shape[1]; ++k) sum += static_cast<double>(fc.data[r * fc.shape[1] + k]) * y3[k];
    out[r] = static_cast<float>(std::max(0.0, sum));
  }
  return out;
}

/** Boxes that exercise every case: nested, identical, overlapping a little and a lot, apart, at each border, partly
    outside the image, one pixel, the whole image. */
std::vector<Box> awkwardBoxes() {
  return {{100, 80, 300, 250}, {150, 120, 100, 90}, {100, 80, 300, 250}, {380, 300, 200, 150}, {0, 0, 40, 30},
          {600, 440, 40, 40},  {-50, 200, 120, 60}, {320, 240, 1, 1},    {0, 0, 640, 480},   {10, 400, 620, 70},
          {250, 0, 30, 480},   {500, 50, 90, 120}};
}

void expectMatchesPlain(int M, std::array<int, 3> channels, unsigned seed) {
  const Weights w = randomWeights(M, channels, 7, seed);
  auto branch = MaskBranch::load(w.st, w.spec, "random.safetensors");
  ASSERT_TRUE(branch) << branch.error().what();
  const std::vector<Box> boxes = awkwardBoxes();
  const int n = static_cast<int>(boxes.size()), W = 640, H = 480;
  const MaskBranch::PerObject objects = branch->perObject(boxes, W, H);
  std::vector<std::vector<float>> plain;
  for (int r = 0; r < n * (n - 1); ++r) {
    const auto [s, o] = ScoreTable::pairOf(r, n);
    plain.push_back(plainBranch(w, boxes[static_cast<size_t>(s)], boxes[static_cast<size_t>(o)], W, H));
  }
  // In pieces of several sizes, starting anywhere: the fast path batches over a piece.
  for (int piece : {1, 5, 32, n * (n - 1)}) {
    float worst = 0, largest = 0;
    for (int r0 = 0; r0 < n * (n - 1); r0 += piece) {
      const int count = std::min(piece, n * (n - 1) - r0);
      layers::Mat got;
      branch->forward(objects, n, r0, count, got);
      ASSERT_EQ(got.cols(), count);
      for (int k = 0; k < count; ++k) {
        const std::vector<float>& want = plain[static_cast<size_t>(r0 + k)];
        for (size_t i = 0; i < want.size(); ++i) {
          worst = std::max(worst, std::abs(got(static_cast<Eigen::Index>(i), k) - want[i]));
          largest = std::max(largest, std::abs(want[i]));
        }
      }
    }
    EXPECT_GT(largest, 0.1f) << "the random weights should not make the branch all zero";
    EXPECT_LE(worst, 1e-4f * std::max(1.f, largest)) << "M = " << M << ", pieces of " << piece;
  }
}

TEST(MaskBranch, DenseConv3PathMatchesPlainConvolutions) { expectMatchesPlain(32, {8, 12, 6}, 7); }

TEST(MaskBranch, DenseConv3PathMatchesWithTheEmbeddedModelsWidths) { expectMatchesPlain(32, {32, 64, 32}, 11); }

TEST(MaskBranch, GeneralPathMatchesPlainConvolutions) { expectMatchesPlain(48, {6, 10, 4}, 3); }

}  // namespace
}  // namespace ogsgg
