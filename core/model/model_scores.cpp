#include "core/model/model_scores.h"

#include <mutex>

namespace ogsgg {

Result<ScoreSet> predictDataset(const SceneGraphModel& model, const Dataset& dataset, const SemanticVectors& vectors, const RunOptions& run) {
  if (vectors.dim() != model.spec().vectorDim)
    return makeError("the word vectors have " + std::to_string(vectors.dim()) + " dimensions; the model was trained on " +
                     std::to_string(model.spec().vectorDim));
  // Every class must have a vector before any work starts.
  std::vector<std::vector<std::vector<float>>> vecs(dataset.images.size());
  for (size_t i = 0; i < dataset.images.size(); ++i) {
    auto v = classVectors(dataset.images[i], dataset.classes.names(), vectors);
    if (!v) return makeError("image " + dataset.images[i].id + ": " + v.error().message);
    vecs[i] = std::move(v).value();
  }
  ScoreSet out;
  out.predicates = model.spec().predicates;
  std::vector<ScoreTable> tables(dataset.images.size());
  RunOptions one{1, {}};  // parallel over images; each image on one thread
  parallelFor(dataset.images.size(), run, [&](size_t i) {
    const SceneGraph& g = dataset.images[i];
    std::vector<Box> boxes;
    for (const SceneObject& o : g.objects) boxes.push_back(o.box);
    tables[i] = model.predict(vecs[i], boxes, g.width, g.height, one);
  });
  for (size_t i = 0; i < dataset.images.size(); ++i) out.images[dataset.images[i].id] = std::move(tables[i]);
  return out;
}

}  // namespace ogsgg
