#pragma once
// The box-mask branch shared by Simple Semantic-Positional and VRD-RANS (internal to core/model):
// conv 5×5/2 → conv 5×5/2 → conv 8×8 valid → dense, each with ReLU. The first convolution is linear in
// its two input channels, so it runs once per object (as subject and as object) and pairs add the two.
// The second is linear too, and its input x = ReLU(A_s + B_o + b) depends on the pair only where both
// boxes reach (A_s is zero outside the subject's support R_s, B_o outside R_o). With U_s = ReLU(A_s + b),
// V_o = ReLU(B_o + b) and c = ReLU(b):
//   x = (U_s − c)·[R_s] + (V_o − c)·[R_o] + c + (x − U_s − V_o + c)·[R_s ∩ R_o],
// so conv2(x) is a per-subject map, a per-object map and a constant map (each computed once), plus the
// convolution of the overlap term, which is sparse: a pair pays only for the cells both boxes reach.

#include <vector>

#include "core/model/model_layers.h"
#include "core/model/model_spec.h"
#include "core/scene/scene_graph.h"

namespace ogsgg {

class MaskBranch {
 public:
  struct PerObject {
    std::vector<layers::Mat> subject, object;  // conv1 of the object's mask in each role: [c1, (M/2)²]
    std::vector<layers::Mat> subjectConv2, objectConv2;  // conv2 (no bias) of (U_s − c)·[R_s], (V_o − c)·[R_o]: [c2, (M/4)²]
    std::vector<std::vector<int>> support;  // cells of the (M/2)² grid that the object's mask reaches through conv1
    std::vector<std::vector<int>> reach;    // outputs of the (M/4)² grid whose conv2 window holds one of those cells
    // When conv3 is dense (M = 32: f = 1), per role the part of conv3 an output p of conv2 adds on its own,
    // W3_p · (ReLU(conv2[p] + K[p]) − ReLU(K[p])), as column p (zero outside `reach`), and the sum of those columns.
    std::vector<layers::Mat> subjectConv3, objectConv3;  // [c3, (M/4)²]
    std::vector<layers::Vec> subjectConv3Sum, objectConv3Sum;
  };
  static Result<MaskBranch> load(const SafeTensors& w, const ModelSpec& spec, const std::string& file);
  PerObject perObject(const std::vector<Box>& boxes, int width, int height) const;
  /** ReLU'd mask vectors [maskDense × count] of the pair rows r0 … r0+count−1 of an image of n objects. */
  void forward(const PerObject& objects, int n, int r0, int count, layers::Mat& out) const;

 private:
  ModelSpec m_spec;
  /** conv2 (5×5, stride 2, padding 2, no bias) of a [c1, (M/2)²] map. */
  layers::Mat conv2(const layers::Mat& x) const;
  /** The outputs of conv2 whose window holds one of the (sorted) cells `support`, sorted. */
  std::vector<int> reachOf(const std::vector<int>& support) const;
  /** The pair rows through conv2 and conv3 with a dense conv3 (f = 1): what only the subject or only the object
      reaches comes from the per-object parts; only the outputs both reach are computed for the pair. */
  void denseConv3(const PerObject& objects, int n, int r0, int count, layers::Mat& y3) const;
  /** The overlap term of conv2 for the pair rows r0 … r0+count−1, added to Y: output p of the k-th pair is column
      (*columnOf)[k·(M/4)² + p] of Y, or that index itself without `columnOf`. The products run per tap of conv2,
      over all the pairs at once. */
  void addOverlaps(const PerObject& objects, int n, int r0, int count, const std::vector<int>* columnOf, layers::Mat& Y) const;

  layers::Mat m_c1a, m_c1b, m_c2, m_c3, m_dense;
  layers::Vec m_b1, m_b2, m_b3, m_bDense;
  layers::Vec m_relu1;         // c = ReLU(b1): conv1's output where no box reaches
  layers::Mat m_constConv2;    // conv2 of the map that is c everywhere: [c2, (M/4)²]
  layers::Mat m_K, m_reluK;    // K = m_constConv2 + b2, and ReLU(K): conv2's output where no box reaches
  layers::Vec m_base3;         // f = 1: conv3 (with its bias, before its ReLU) of ReLU(K)
};

}  // namespace ogsgg
