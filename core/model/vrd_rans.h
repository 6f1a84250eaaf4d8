#pragma once
// VRD-RANS's head for the Eigen engine (internal to core/model; DESIGN.md "Networks"): the semantic
// branch, score₀ from the feature map's mean, then attention iterations (dense → dense → GRU → four
// transposed convolutions → bilinear 10×10 → softmax over the cells → attention-weighted visual
// vector), each adding a score; the output is their mean. The parts of the two dense layers fed by
// the non-visual vector are computed once per pair, not per iteration; the decoder's transposed
// convolutions (fixed 1×1 → 16×16 sizes) and the resize are dense matrices.

#include "core/model/feature_backbone.h"
#include "core/model/model_layers.h"
#include "core/model/model_spec.h"

namespace ogsgg {

class RansHead {
 public:
  struct PerObject {
    layers::Mat subject, object;  // the semantic branch's first dense, per object in each role
  };
  struct PerImage {
    layers::Mat features;          // C × 100
    layers::Vec scoreVis0, iterVis0;  // the visual parts of score₀ and of the first iteration
  };
  static Result<RansHead> load(const SafeTensors& w, const ModelSpec& spec, const std::string& file);
  PerObject perObject(const layers::Mat& vectors) const;  // vectors: [V, n]
  PerImage perImage(const FeatureMap& features) const;
  /** Scores [P × count] of the pair rows r0 … r0+count−1, given their ReLU'd mask vectors. */
  void forward(const PerObject& objects, const PerImage& image, const layers::Mat& maskVectors, int n, int r0, int count,
               layers::Mat& scores) const;

 private:
  ModelSpec m_spec;
  layers::Mat m_sem1s, m_sem1o, m_sem2, m_scoreN, m_scoreV, m_it1N, m_it1V, m_it2, m_gruI, m_gruH, m_d1, m_d2, m_d3, m_d4;
  layers::Vec m_semB1, m_semB2, m_scoreB, m_it1B, m_it2B, m_gruBI, m_gruBH, m_e1, m_e2, m_e3, m_e4;
};

}  // namespace ogsgg
