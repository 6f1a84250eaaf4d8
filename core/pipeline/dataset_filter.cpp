#include "core/pipeline/dataset_filter.h"

#include <algorithm>
#include <set>

#include "core/util/text.h"

namespace ogsgg {

Status ImageFilter::check(const Vocabulary& classes) const {
  std::vector<std::string> unknown;
  for (const auto* list : {&withClasses, &withoutClasses})
    for (const std::string& c : *list)
      if (!classes.find(c)) unknown.push_back("\"" + c + "\"");
  if (!unknown.empty()) return makeError("not classes of the dataset: " + join(unknown, ", "));
  return okStatus();
}

Dataset filterImages(const Dataset& dataset, const ImageFilter& filter, FilterReport* report) {
  Dataset out;
  out.classes = dataset.classes;
  out.predicates = dataset.predicates;
  std::set<int> with, without;
  for (const std::string& c : filter.withClasses) with.insert(*dataset.classes.find(c));
  for (const std::string& c : filter.withoutClasses) without.insert(*dataset.classes.find(c));
  FilterReport r;
  r.imagesIn = dataset.images.size();
  for (const SceneGraph& g : dataset.images) {
    bool tagOk = true;
    for (const auto& [tag, value] : filter.tagEquals) {
      auto it = g.tags.find(tag);
      tagOk = tagOk && it != g.tags.end() && it->second == value;
    }
    if (!tagOk) {
      ++r.droppedByTag;
      continue;
    }
    const bool hasWanted = with.empty() || std::any_of(g.objects.begin(), g.objects.end(), [&](const SceneObject& o) { return with.count(o.cls); });
    const bool hasUnwanted = std::any_of(g.objects.begin(), g.objects.end(), [&](const SceneObject& o) { return without.count(o.cls); });
    if (!hasWanted || hasUnwanted) {
      ++r.droppedByClasses;
      continue;
    }
    out.images.push_back(g);
  }
  r.imagesKept = out.images.size();
  if (report) *report = r;
  return out;
}

Dataset mapPredicates(const Dataset& dataset, const PredicateMap& map, const Ontology* ontology, const ClassBinding* classes,
                      const MappingOptions& options, const RunOptions& run, FilterReport* report) {
  // The tensor over the ontology classes the source classes bind to, to ask C per triplet.
  std::optional<ConstraintTensor> tensor;
  std::vector<int> tensorPos;  // ontology class -> tensor position
  if (ontology && classes) {
    std::vector<int> bound;
    for (int c : classes->ontologyClass)
      if (c >= 0 && std::find(bound.begin(), bound.end(), c) == bound.end()) bound.push_back(c);
    tensor = ConstraintTensor::build(*ontology, bound, options.semantics);
    tensorPos.assign(static_cast<size_t>(ontology->classCount()), -1);
    for (size_t i = 0; i < bound.size(); ++i) tensorPos[static_cast<size_t>(bound[i])] = static_cast<int>(i);
  }
  auto classPos = [&](int sourceClass) {
    if (!tensor) return -1;
    const int c = classes->ontologyClass[static_cast<size_t>(sourceClass)];
    return c < 0 ? -1 : tensorPos[static_cast<size_t>(c)];
  };

  struct Local {
    SceneGraph graph;
    std::vector<size_t> kept, dropped, byTarget;
    size_t resolvedByClasses = 0, byPolicy = 0, byConstraints = 0;
  };
  std::vector<Local> results(dataset.images.size());
  const size_t nSource = static_cast<size_t>(dataset.predicates.size()), nTarget = static_cast<size_t>(map.targets.size());
  parallelFor(dataset.images.size(), run, [&](size_t i) {
    const SceneGraph& g = dataset.images[i];
    Local& l = results[i];
    l.kept.assign(nSource, 0);
    l.dropped.assign(nSource, 0);
    l.byTarget.assign(nTarget, 0);
    l.graph.id = g.id;
    l.graph.width = g.width;
    l.graph.height = g.height;
    l.graph.objects = g.objects;
    l.graph.tags = g.tags;
    for (const Triplet& t : g.triplets) {
      const auto& targets = map.targetsOf[static_cast<size_t>(t.p)];
      std::vector<int> chosen;
      const int s = classPos(g.objects[static_cast<size_t>(t.s)].cls), o = classPos(g.objects[static_cast<size_t>(t.o)].cls);
      const bool known = s >= 0 && o >= 0;
      std::vector<int> admitted;
      if (known)
        for (int target : targets)
          if (tensor->allowed(s, o, map.targetProperty[static_cast<size_t>(target)])) admitted.push_back(target);
      if (targets.size() == 1) {
        if (!(options.enforceConstraints && known && admitted.empty())) chosen = targets;
        else ++l.byConstraints;
      } else if (targets.size() > 1) {
        if (known && !admitted.empty()) {
          chosen = admitted;
          ++l.resolvedByClasses;
        } else if (options.enforceConstraints && known) {
          ++l.byConstraints;
        } else {
          ++l.byPolicy;
          if (options.ambiguous == AmbiguousPolicy::All) chosen = targets;
          else if (options.ambiguous == AmbiguousPolicy::First) chosen = {targets.front()};
        }
      }
      if (chosen.empty()) {
        ++l.dropped[static_cast<size_t>(t.p)];
        continue;
      }
      ++l.kept[static_cast<size_t>(t.p)];
      for (int target : chosen)
        if (l.graph.addTriplet({t.s, target, t.o})) ++l.byTarget[static_cast<size_t>(target)];
    }
  });

  Dataset out;
  out.classes = dataset.classes;
  out.predicates = map.targets;
  FilterReport r;
  r.imagesIn = dataset.images.size();
  r.keptBySource.assign(nSource, 0);
  r.droppedBySource.assign(nSource, 0);
  r.byTarget.assign(nTarget, 0);
  for (size_t i = 0; i < results.size(); ++i) {
    Local& l = results[i];
    r.tripletsIn += dataset.images[i].triplets.size();
    for (size_t k = 0; k < nSource; ++k) {
      r.keptBySource[k] += l.kept[k];
      r.droppedBySource[k] += l.dropped[k];
    }
    for (size_t k = 0; k < nTarget; ++k) r.byTarget[k] += l.byTarget[k];
    r.ambiguousResolvedByClasses += l.resolvedByClasses;
    r.ambiguousByPolicy += l.byPolicy;
    r.droppedByConstraints += l.byConstraints;
    if (l.graph.triplets.empty()) {
      ++r.droppedNoTriplets;
      continue;
    }
    r.tripletsOut += l.graph.triplets.size();
    out.images.push_back(std::move(l.graph));
  }
  r.imagesKept = out.images.size();
  if (report) *report = r;
  return out;
}

}  // namespace ogsgg
