#pragma once
// Building blocks of the Eigen engine (internal to core/model): PyTorch tensors as Eigen matrices,
// im2col, BatchNorm folding, and transposed convolutions and bilinear resizes of a fixed input size
// as dense matrices (VRD-RANS's attention decoder runs on 1×1 → 16×16 maps, so each layer is a
// small matrix product).

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "core/model/safetensors.h"

namespace ogsgg::layers {

using Mat = Eigen::MatrixXf;
using Vec = Eigen::VectorXf;
using RowMajor = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/** PyTorch weights are [out, in] row-major. */
Mat asMatrix(const Tensor& t, Eigen::Index rows, Eigen::Index cols);
Vec asVector(const Tensor& t);

/** The named tensors with exactly these shapes, or the first error (file, tensor, both shapes). */
Result<std::vector<const Tensor*>> tensors(const SafeTensors& w, const std::vector<std::pair<std::string, std::vector<size_t>>>& wanted,
                                           const std::string& file);

/**
 * im2col of a C × (H·W) feature map (column = one pixel, its C channels contiguous) for a k×k kernel,
 * stride s, padding p, written from column `at`. Rows are ordered (ky·k + kx)·C + c, so each tap
 * copies C contiguous floats; permuteConvWeights orders the weights to match.
 */
void im2col(const float* in, int C, int H, int W, int k, int s, int p, Mat& out, Eigen::Index at);
Mat permuteConvWeights(const Tensor& t, int out, int C, int k);

/** Eval-mode BatchNorm as x ↦ a ⊙ x + b. */
struct Affine {
  Vec a, b;
};
Affine batchNorm(const Tensor& gamma, const Tensor& beta, const Tensor& mean, const Tensor& var, float eps);
/** W·[…, a ⊙ x + b, …] + c = W'·[…, x, …] + c': the affine of the inputs in columns [at, at + |a|) folded into W and c. */
void foldIntoInputs(Mat& W, Vec& c, Eigen::Index at, const Affine& bn);

/**
 * ConvTranspose2d(k3, s2, padding 1, output padding 1) on a C_in × side × side input (side → 2·side),
 * weights [C_in, C_out, 3, 3], as a matrix from the channel-major flattened input to the output.
 */
Mat convTransposeMatrix(const Tensor& weight, int cin, int cout, int side);
/** The bias of that layer, one value per output cell (channel-major). */
Vec expandBias(const Tensor& bias, int cells);
/** Bilinear resize (align_corners = false, as torch's interpolate) of a side × side map as a [to², from²] matrix. */
Mat bilinearMatrix(int from, int to);

}  // namespace ogsgg::layers
