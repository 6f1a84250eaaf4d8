#pragma once
// The architecture header of a weights file (safetensors __metadata__.ogsgg): which of the three
// networks of DESIGN.md "Networks", its widths, predicates, vector source and (VRD-RANS) backbone.

#include <array>
#include <string>
#include <vector>

#include "core/model/feature_backbone.h"
#include "core/util/result.h"

namespace ogsgg {

/** The three networks, by the names weights files, the CLI and the experiment use. */
inline const std::vector<std::string>& architectureNames() {
  static const std::vector<std::string> names{"simple-semantic", "simple-semantic-positional", "vrd-rans"};
  return names;
}
/** Empty when `name` is one of them; else the error's sentence. */
std::string architectureProblem(const std::string& name);

struct ModelSpec {
  std::string architecture = "simple-semantic";  // or "simple-semantic-positional", "vrd-rans"
  int vectorDim = 250;
  int hidden = 800;                          // fused dense: 800 / 1200; VRD-RANS: the iteration's first dense (1024)
  std::vector<std::string> predicates;
  int maskSize = 64;                         // mask branch (semantic-positional, VRD-RANS)
  std::array<int, 3> maskChannels{96, 128, 64};
  int maskDense = 250;                       // 250 (semantic-positional) or 512 (VRD-RANS)
  int semanticWidth = 512;                   // VRD-RANS: both dense layers of the semantic branch
  int stateSize = 512;                       // VRD-RANS: the second iteration dense and the GRU state
  int iterations = 5;                        // VRD-RANS: attention steps after score₀
  BackboneSpec backbone;                     // VRD-RANS: where the 10×10 feature map comes from
  float bnEps = 1e-5f;
  std::string vectors;                       // where the class vectors came from (for the user)

  bool positional() const { return architecture == "simple-semantic-positional"; }
  bool rans() const { return architecture == "vrd-rans"; }
  bool hasMask() const { return positional() || rans(); }
  int maskFeature() const { return maskSize / 4 - 7; }  // side of the last conv's output (k8, valid)
  int nonVisual() const { return maskDense + semanticWidth; }
  /** The paper's widths for an architecture (mask sizes and vector dimension untouched). */
  static ModelSpec defaults(const std::string& architecture);
  Status check() const;
  std::string toJson() const;
  static Result<ModelSpec> fromJson(const std::string& json, const std::string& file);
};

}  // namespace ogsgg
