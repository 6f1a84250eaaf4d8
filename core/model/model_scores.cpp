#include "core/model/model_scores.h"

#include <atomic>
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
  // No image larger than the limit, every class with a vector, and (VRD-RANS) every image with a readable file,
  // before any work starts.
  std::vector<size_t> pairs(dataset.images.size());
  size_t totalPairs = 0;
  for (size_t i = 0; i < dataset.images.size(); ++i) {
    const size_t n = dataset.images[i].objects.size();
    if (options.maxObjects > 0 && n > static_cast<size_t>(options.maxObjects))
      return makeError("image " + printable(dataset.images[i].id, 80) + " has " + std::to_string(n) + " objects, " + std::to_string(n * (n - 1)) +
                       " pairs to score: more than the limit of " + std::to_string(options.maxObjects) + " objects (" +
                       std::to_string(static_cast<size_t>(options.maxObjects) * (options.maxObjects - 1)) + " pairs); raise the limit to score it");
    pairs[i] = n >= 2 ? n * (n - 1) : 0;
    totalPairs += pairs[i];
  }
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
  // Small images in parallel, one thread each; an image with more pairs than a thread's even share alone, on
  // every thread. Progress counts pairs, reported on the caller's thread.
  const size_t threads = static_cast<size_t>(options.run.threadCount());
  const size_t share = std::max<size_t>(1, totalPairs / threads);
  std::vector<size_t> small, large;
  for (size_t i = 0; i < dataset.images.size(); ++i) (pairs[i] > share && threads > 1 ? large : small).push_back(i);
  std::vector<ScoreTable> tables(dataset.images.size());
  std::vector<std::optional<Error>> errors(dataset.images.size());
  std::atomic<size_t> pairsDone{0};
  bool cancelled = false;
  auto report = [&](size_t done) {
    if (options.run.progress && !options.run.progress(done, totalPairs)) cancelled = true;
    return !cancelled;
  };
  auto score = [&](size_t i, const RunOptions& run) {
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
    tables[i] = model.predict(vecs[i], boxes, g.width, g.height, features ? &*features : nullptr, run);
  };
  RunOptions outer{options.run.threads, {}};
  if (options.run.progress) outer.progress = [&](size_t, size_t) { return report(pairsDone.load()); };
  const RunOptions one{1, {}};
  bool finished = parallelFor(small.size(), outer, [&](size_t k) {
    score(small[k], one);
    pairsDone += pairs[small[k]];
  });
  for (size_t i : large) {
    if (!finished || cancelled) break;
    const size_t before = pairsDone.load();
    RunOptions inner{options.run.threads, {}};
    if (options.run.progress) inner.progress = [&, before, i](size_t done, size_t total) { return report(before + pairs[i] * done / std::max<size_t>(1, total)); };
    score(i, inner);
    pairsDone += pairs[i];
  }
  if (!finished || cancelled) return cancelledError("prediction");
  for (auto& e : errors)
    if (e) return *e;
  ScoreSet out;
  out.predicates = model.spec().predicates;
  for (size_t i = 0; i < dataset.images.size(); ++i) out.images[dataset.images[i].id] = std::move(tables[i]);
  return out;
}

}  // namespace ogsgg
