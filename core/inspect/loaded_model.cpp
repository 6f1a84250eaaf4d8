#include "core/inspect/loaded_model.h"

#include <optional>


namespace ogsgg {

Result<std::shared_ptr<const LoadedModel>> LoadedModel::load(const std::string& weights, const std::string& vectorsPath) {
  auto m = std::make_shared<LoadedModel>();
  m->path = weights;
  auto model = SceneGraphModel::load(weights);
  if (!model) return model.error();
  m->model = std::make_unique<SceneGraphModel>(std::move(model).value());
  auto vectors = SemanticVectors::load(vectorsPath);
  if (!vectors) return vectors.error();
  m->vectors = std::make_unique<SemanticVectors>(std::move(vectors).value());
  if (m->model->spec().rans()) {
    auto b = makeBackbone(m->model->spec().backbone);
    if (!b) return b.error();
    m->backbone = std::move(b).value();
  }
  return std::shared_ptr<const LoadedModel>(std::move(m));
}

Result<ScoreTable> predictImage(const LoadedModel& m, const Dataset& dataset, const SceneGraph& image, const std::string& imageFile) {
  auto vecs = classVectors(image, dataset.classes.names(), *m.vectors);
  if (!vecs) return vecs.error();
  std::vector<Box> boxes;
  for (const SceneObject& o : image.objects) boxes.push_back(o.box);
  std::optional<FeatureMap> features;
  if (m.backbone && image.objects.size() >= 2) {
    auto f = m.backbone->featuresOfFile(imageFile);
    if (!f) return f.error();
    features = std::move(f).value();
  }
  const ScoreTable raw = m.model->predict(*vecs, boxes, image.width, image.height, features ? &*features : nullptr, {1, {}});
  return alignScores(raw, m.model->spec().predicates, dataset.predicates.names());  // model columns -> dataset predicates (NaN: none)
}

}  // namespace ogsgg
