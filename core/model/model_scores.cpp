#include "core/model/model_scores.h"

#include <optional>
#include <set>

#include "core/scene/image_files.h"
#include "core/util/text.h"

namespace ogsgg {

Result<ScoreSet> predictDataset(const SceneGraphModel& model, const Dataset& dataset, const SemanticVectors& vectors, const PredictOptions& options) {
  if (vectors.dim() != model.spec().vectorDim)
    return makeError("the word vectors have " + std::to_string(vectors.dim()) + " dimensions; the model was trained on " +
                     std::to_string(model.spec().vectorDim));
  // Scores are keyed by image id: two images with one id would silently become one.
  {
    std::set<std::string> ids;
    for (const SceneGraph& g : dataset.images)
      if (!ids.insert(g.id).second) return makeError("the dataset has two images with the id \"" + printable(g.id, 80) + "\"; ids must be unique");
  }
  // Every class must have a vector, and (VRD-RANS) every image a readable file, before any work starts.
  std::vector<std::vector<std::vector<float>>> vecs(dataset.images.size());
  for (size_t i = 0; i < dataset.images.size(); ++i) {
    auto v = classVectors(dataset.images[i], dataset.classes.names(), vectors);
    if (!v) return makeError("image " + dataset.images[i].id + ": " + v.error().message);
    vecs[i] = std::move(v).value();
  }
  std::unique_ptr<FeatureBackbone> own;
  const FeatureBackbone* backbone = options.backbone;
  std::vector<std::string> files(dataset.images.size());
  if (model.spec().rans()) {
    if (options.imagesDir.empty()) return makeError("a VRD-RANS model looks at the images: give the folder of the dataset's images");
    if (!backbone) {
      auto b = makeBackbone(model.spec().backbone);
      if (!b) return b.error();
      own = std::move(b).value();
      backbone = own.get();
    }
    for (size_t i = 0; i < dataset.images.size(); ++i) {
      auto f = findImage(options.imagesDir, dataset.images[i].id);
      if (!f) return f.error();
      files[i] = *f;
    }
  }
  ScoreSet out;
  out.predicates = model.spec().predicates;
  std::vector<ScoreTable> tables(dataset.images.size());
  std::vector<std::optional<Error>> errors(dataset.images.size());
  RunOptions one{1, {}};  // parallel over images; each image on one thread
  const bool finished = parallelFor(dataset.images.size(), options.run, [&](size_t i) {
    const SceneGraph& g = dataset.images[i];
    std::vector<Box> boxes;
    for (const SceneObject& o : g.objects) boxes.push_back(o.box);
    std::optional<FeatureMap> features;
    if (backbone && g.objects.size() >= 2) {
      auto f = backbone->featuresOfFile(files[i]);
      if (!f) {
        errors[i] = f.error();
        return;
      }
      features = std::move(f).value();
    }
    tables[i] = model.predict(vecs[i], boxes, g.width, g.height, features ? &*features : nullptr, one);
  });
  if (!finished) return cancelledError("prediction");
  for (auto& e : errors)
    if (e) return *e;
  for (size_t i = 0; i < dataset.images.size(); ++i) out.images[dataset.images[i].id] = std::move(tables[i]);
  return out;
}

}  // namespace ogsgg
