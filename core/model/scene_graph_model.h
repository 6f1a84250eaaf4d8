#pragma once
// The embedded scene graph networks (OG-SGG §4.1, §7; DESIGN.md "Networks") for inference with
// Eigen, one image at a time: every ordered pair batched, BatchNorm folded into the next layer, the
// per-object parts of the first layers computed once per object (the first mask convolution is
// linear in its two channels), multithreaded over pairs. Architectures: simple-semantic and
// simple-semantic-positional, with the mask size and widths taken from the weights' header.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "core/eval/score_table.h"
#include "core/model/safetensors.h"
#include "core/model/semantic_vectors.h"
#include "core/scene/scene_graph.h"
#include "core/util/parallel.h"

namespace ogsgg {

struct ModelSpec {
  std::string architecture = "simple-semantic";  // or "simple-semantic-positional"
  int vectorDim = 250;
  int hidden = 800;                          // 800 (simple-semantic) or 1200 (semantic-positional)
  std::vector<std::string> predicates;
  int maskSize = 64;                         // semantic-positional only
  std::array<int, 3> maskChannels{96, 128, 64};
  int maskDense = 250;
  float bnEps = 1e-5f;
  std::string vectors;                       // where the class vectors came from (for the user)

  bool positional() const { return architecture == "simple-semantic-positional"; }
  int maskFeature() const { return maskSize / 4 - 7; }  // side of the last conv's output (k8, valid)
  Status check() const;
  std::string toJson() const;
  static Result<ModelSpec> fromJson(const std::string& json, const std::string& file);
};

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
