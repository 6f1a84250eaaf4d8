#include "core/model/model_spec.h"

#include <algorithm>

#include "core/util/json_document.h"

#include <nlohmann/json.hpp>

namespace ogsgg {

std::string architectureProblem(const std::string& name) {
  const auto& names = architectureNames();
  if (std::find(names.begin(), names.end(), name) != names.end()) return {};
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return "architecture \"" + name + "\" is not one of " + list;
}

ModelSpec ModelSpec::defaults(const std::string& architecture) {
  ModelSpec s;
  s.architecture = architecture;
  s.hidden = architecture == "simple-semantic" ? 800 : architecture == "vrd-rans" ? 1024 : 1200;
  s.maskDense = architecture == "vrd-rans" ? 512 : 250;
  return s;
}

Status ModelSpec::check() const {
  if (const std::string problem = architectureProblem(architecture); !problem.empty()) return makeError(problem);
  if (vectorDim < 1 || hidden < 1 || predicates.empty()) return makeError("vector_dim, hidden and predicates must be given");
  // Sizes past these are no network this project trains or runs (hidden 10⁹ asks LibTorch for terabytes).
  constexpr int kWidest = 65536;
  if (vectorDim > kWidest || hidden > kWidest) return makeError("vector_dim and hidden must be at most " + std::to_string(kWidest));
  if (predicates.size() > 100000) return makeError("at most 100,000 predicates");
  if (hasMask() && maskSize > 512) return makeError("mask_size " + std::to_string(maskSize) + " is more than 512");
  if (rans() && (semanticWidth > kWidest || stateSize > kWidest || iterations > 100))
    return makeError("semantic_width and state_size must be at most " + std::to_string(kWidest) + ", iterations at most 100");
  if (hasMask() && (maskSize % 4 != 0 || maskFeature() < 1))
    return makeError("mask_size " + std::to_string(maskSize) + " must be a multiple of 4 and at least 32");
  if (rans() && (semanticWidth < 1 || stateSize < 1 || iterations < 0 || backbone.channels < 1))
    return makeError("semantic_width, state_size and the backbone's channels must be positive, iterations not negative");
  return okStatus();
}

std::string ModelSpec::toJson() const {
  nlohmann::json j{{"architecture", architecture}, {"vector_dim", vectorDim}, {"hidden", hidden}, {"predicates", predicates},
                   {"bn_eps", bnEps}, {"vectors", vectors}};
  if (hasMask()) {
    j["mask_size"] = maskSize;
    j["mask_channels"] = maskChannels;
    j["mask_dense"] = maskDense;
  }
  if (rans()) {
    j["semantic_width"] = semanticWidth;
    j["state_size"] = stateSize;
    j["iterations"] = iterations;
    j["backbone"] = nlohmann::json::parse(backbone.toJson());
  }
  return j.dump();
}

Result<ModelSpec> ModelSpec::fromJson(const std::string& text, const std::string& file) {
  ModelSpec s;
  try {
    const auto j = nlohmann::json::parse(text);
    s.architecture = j.at("architecture").get<std::string>();
    s.vectorDim = j.at("vector_dim").get<int>();
    s.hidden = j.at("hidden").get<int>();
    s.predicates = j.at("predicates").get<std::vector<std::string>>();
    s.bnEps = j.value("bn_eps", 1e-5f);
    s.vectors = j.value("vectors", "");
    if (j.contains("mask_size")) s.maskSize = j["mask_size"].get<int>();
    if (j.contains("mask_channels")) s.maskChannels = j["mask_channels"].get<std::array<int, 3>>();
    if (j.contains("mask_dense")) s.maskDense = j["mask_dense"].get<int>();
    s.semanticWidth = j.value("semantic_width", 512);
    s.stateSize = j.value("state_size", 512);
    s.iterations = j.value("iterations", 5);
    if (j.contains("backbone")) {
      auto b = BackboneSpec::fromJson(j["backbone"].dump());
      if (!b) return makeFileError(file, "model header: " + b.error().message);
      s.backbone = *b;
    }
  } catch (const std::exception& e) {
    return makeFileError(file, "has no readable model header (__metadata__.ogsgg): " + jsonAccessError(e));
  }
  if (auto st = s.check(); !st) return makeFileError(file, st.error().message);
  return s;
}

}  // namespace ogsgg
