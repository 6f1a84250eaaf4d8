#pragma once
// The embedded scene graph networks (OG-SGG §4.1, §7; DESIGN.md "Networks") for inference with
// Eigen, one image at a time: every ordered pair batched, BatchNorm folded into the next layer, the
// per-object parts of the first layers computed once per object (the first mask convolution is
// linear in its two channels), multithreaded over pairs. Architectures: simple-semantic,
// simple-semantic-positional and vrd-rans, with the mask size and widths taken from the weights' header.

#include <memory>
#include <string>
#include <vector>

#include "core/scores/score_table.h"
#include "core/model/feature_backbone.h"
#include "core/model/model_spec.h"
#include "core/model/safetensors.h"
#include "core/model/semantic_vectors.h"
#include "core/scene/scene_graph.h"
#include "core/util/parallel.h"

namespace ogsgg {

class SceneGraphModel {
 public:
  static Result<SceneGraphModel> load(const std::string& path);
  static Result<SceneGraphModel> fromTensors(const SafeTensors& weights, const std::string& name);
  SceneGraphModel(SceneGraphModel&&) noexcept;
  SceneGraphModel& operator=(SceneGraphModel&&) noexcept;
  ~SceneGraphModel();

  const ModelSpec& spec() const { return m_spec; }
  /** Scores of every ordered pair of the objects (vectors: spec().vectorDim each; boxes in the image's pixels). */
  ScoreTable predict(const std::vector<std::vector<float>>& vectors, const std::vector<Box>& boxes, int width, int height,
                     const RunOptions& run = {}) const;
  /** The same with the image's feature map (VRD-RANS needs one: spec().backbone.channels × 10 × 10). */
  ScoreTable predict(const std::vector<std::vector<float>>& vectors, const std::vector<Box>& boxes, int width, int height,
                     const FeatureMap* features, const RunOptions& run = {}) const;

 private:
  SceneGraphModel() = default;
  struct Impl;
  ModelSpec m_spec;
  std::unique_ptr<Impl> m_impl;
};

/** Vectors of an image's classes (by name, normalised as in training); an error names every class not covered. */
Result<std::vector<std::vector<float>>> classVectors(const SceneGraph& image, const std::vector<std::string>& classNames,
                                                      const SemanticVectors& vectors);

}  // namespace ogsgg
