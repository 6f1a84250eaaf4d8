#pragma once
// A seeded dataset of n images for format round trips: 40 classes, 12 predicates, up to 11 boxes an image with
// fractions a binary double holds exactly (.25, .5, .75), random triplets, some detector scores, some tags.

#include <random>
#include <string>

#include "core/scene/dataset.h"

namespace ogsgg::test {

inline Dataset generatedDataset(size_t n, bool numericIds, bool scores = true) {
  std::mt19937 rng(29);
  Dataset ds;
  for (int c = 0; c < 40; ++c) ds.classes.add("class " + std::to_string(c));
  for (int p = 0; p < 12; ++p) ds.predicates.add("predicate " + std::to_string(p));
  for (size_t i = 0; i < n; ++i) {
    SceneGraph g;
    g.id = numericIds ? std::to_string(1000 + i) : "scene_" + std::to_string(i);
    g.width = 640;
    g.height = 480;
    const int objects = static_cast<int>(rng() % 12);
    for (int k = 0; k < objects; ++k) {
      SceneObject o{static_cast<int>(rng() % 40), {rng() % 600 + 0.25, rng() % 400 + 0.5, rng() % 200 + 1.0, rng() % 200 + 1.75}, std::nullopt};
      if (scores && k % 3 == 0) o.score = static_cast<float>(rng() % 1000) / 1000.0f;
      g.objects.push_back(o);
    }
    for (int t = 0; objects > 1 && t < objects * 2; ++t) {
      const int s = static_cast<int>(rng() % objects), o = static_cast<int>(rng() % objects);
      if (s != o) g.addTriplet({s, static_cast<int>(rng() % 12), o});
    }
    if (i % 7 == 0) g.tags["location"] = "indoors";
    ds.images.push_back(std::move(g));
  }
  return ds;
}

}  // namespace ogsgg::test
