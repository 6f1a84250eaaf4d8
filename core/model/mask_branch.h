#pragma once
// The box-mask branch shared by Simple Semantic-Positional and VRD-RANS (internal to core/model):
// conv 5×5/2 → conv 5×5/2 → conv 8×8 valid → dense, each with ReLU. The first convolution is linear in
// its two input channels, so it runs once per object (as subject and as object) and pairs add the two.

#include <vector>

#include "core/model/model_layers.h"
#include "core/model/model_spec.h"
#include "core/scene/scene_graph.h"

namespace ogsgg {

class MaskBranch {
 public:
  struct PerObject {
    std::vector<layers::Mat> subject, object;  // conv1 of the object's mask in each role: [c1, (M/2)²]
  };
  static Result<MaskBranch> load(const SafeTensors& w, const ModelSpec& spec, const std::string& file);
  PerObject perObject(const std::vector<Box>& boxes, int width, int height) const;
  /** ReLU'd mask vectors [maskDense × count] of the pair rows r0 … r0+count−1 of an image of n objects. */
  void forward(const PerObject& objects, int n, int r0, int count, layers::Mat& out) const;

 private:
  ModelSpec m_spec;
  layers::Mat m_c1a, m_c1b, m_c2, m_c3, m_dense;
  layers::Vec m_b1, m_b2, m_b3, m_bDense;
};

}  // namespace ogsgg
