#pragma once
// Synthetic scene graph datasets (issue: sample data, training data of the embedded model, bench of
// the paper's experiment): a latent 3D layout per image, true relations from the geometry, and an
// annotation as the profile's annotators would write it (VG-like: sparse, aliased, noisy; TERESA-like:
// dense, exact). Image i of (profile, seed) is the same on every machine and every run.

#include <optional>
#include <random>

#include "core/scene/dataset.h"
#include "core/synth/layout.h"
#include "core/synth/profiles.h"
#include "core/util/parallel.h"

namespace ogsgg::synth {

struct TrueRelation {
  int s, o;
  Rel rel;
};

struct SynthScene {
  World world;
  std::vector<int> shown;               // world object of each annotated scene object
  std::vector<TrueRelation> relations;  // between world objects
  SceneGraph graph;                     // the annotation
};

class SceneGenerator {
 public:
  SceneGenerator(Profile profile, unsigned seed);
  Profile profile() const { return m_profile; }
  /** Image `index` (0-based); its id is index + 1. */
  SynthScene scene(size_t index) const;
  Dataset dataset(size_t images, const RunOptions& run = {}) const;
  /** The dataset's vocabularies, with no images. */
  Dataset emptyDataset() const;

 private:
  Profile m_profile;
  unsigned m_seed;
};

/** True relations of a world, from its geometry and supports. */
std::vector<TrueRelation> trueRelations(const World& world, Profile profile);

}  // namespace ogsgg::synth
