#include "core/pipeline/model_predictions.h"

#include <optional>

#include "core/pipeline/predicate_map.h"
#include "core/util/text.h"

namespace ogsgg {

Result<PredictionsWithBoxes> readModelPredictions(const ModelPredictionsSource& source, const Ontology& ontology, const Vocabulary& testPredicates,
                                                  std::vector<std::string>* notes) {
  const std::string info = source.info.empty() ? predictionInfoPathFor(source.predictions) : source.info;
  std::optional<std::vector<std::vector<int>>> sources;
  if (!source.predicateMap.empty()) {
    auto names = readSgbPredicateNames(info);
    if (!names) return names.error();
    auto table = readNameMap(source.predicateMap, source.mapName, "predicate_map");
    if (!table) return table.error();
    auto map = PredicateMap::bind(*table, ontology, Vocabulary(*names));
    if (!map) return map.error();
    if (notes) notes->insert(notes->end(), map->warnings.begin(), map->warnings.end());
    sources = map->sourcesOf(testPredicates);
  }
  auto predictions = readSgbPredictions(source.predictions, info, testPredicates, sources ? &*sources : nullptr);
  if (!predictions) return predictions.error();
  if (!source.classMap.empty()) {
    auto table = readNameMap(source.classMap, source.mapName, "class_map");
    if (!table) return table.error();
    Vocabulary& classes = predictions->detections.classes;
    auto binding = ClassBinding::fromMap(*table, ontology, classes);
    if (!binding) return binding.error();
    if (notes) notes->insert(notes->end(), binding->warnings.begin(), binding->warnings.end());
    // Renamed to the ontology's labels; two model classes mapped to one ontology class become one class.
    Vocabulary renamed;
    std::vector<int> id(static_cast<size_t>(classes.size()));
    for (int c = 0; c < classes.size(); ++c) {
      const int k = binding->ontologyClass[static_cast<size_t>(c)];
      const std::string name = k >= 0 ? ontology.cls(k).label : classes.name(c);
      const auto have = renamed.find(name);
      id[static_cast<size_t>(c)] = have ? *have : renamed.add(name);
    }
    for (SceneGraph& g : predictions->detections.images)
      for (SceneObject& obj : g.objects) obj.cls = id[static_cast<size_t>(obj.cls)];
    classes = renamed;
  }
  if (notes && !predictions->unmatchedPredicates.empty())
    notes->push_back("the model's predicates " + join(predictions->unmatchedPredicates, ", ") + " are not the test set's: not ranked");
  return predictions;
}

}  // namespace ogsgg
