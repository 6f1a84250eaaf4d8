#pragma once
// The scene graph of one image: objects (a class and a box) and relation triplets.
// Class and predicate ids index the dataset's Vocabulary; the ontology is bound separately.

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace ogsgg {

/** Axis-aligned box in image pixels: top-left corner, width and height. */
struct Box {
  double x = 0, y = 0, w = 0, h = 0;
  bool operator==(const Box&) const = default;
};

/** The limits every reader enforces, so that no later step sees a size that overflows an int or a
 *  coordinate that is not a number: image sides up to 1,000,000 pixels, box values finite and within
 *  ±10^9 (boxes may reach outside their image). */
inline constexpr int64_t kMaxImageSide = 1'000'000;
inline constexpr double kMaxCoordinate = 1e9;
/** Empty when the box is usable; else what is wrong with it. */
std::string boxProblem(const Box& box);

struct SceneObject {
  int cls = -1;  // index into the class vocabulary
  Box box;
  /** A detector's confidence in [0, 1] for a proposed box; none for an annotated one. */
  std::optional<float> score;
  bool operator==(const SceneObject&) const = default;
};

/** (subject, predicate, object): object indices into SceneGraph::objects, predicate into the vocabulary. */
struct Triplet {
  int s = -1;
  int p = -1;
  int o = -1;
  bool operator==(const Triplet&) const = default;
  auto operator<=>(const Triplet&) const = default;
};

/** Who annotated an image and when: og-sgg JSON's optional "annotator" and "annotated" (ISO 8601, UTC) of an image,
    which older readers pass over; empty when not recorded. */
struct Provenance {
  std::string annotator;
  std::string time;
  bool empty() const { return annotator.empty() && time.empty(); }
  bool operator==(const Provenance&) const = default;
};

struct SceneGraph {
  std::string id;
  int width = 0;
  int height = 0;
  std::vector<SceneObject> objects;
  std::vector<Triplet> triplets;
  std::map<std::string, std::string> tags;  // optional per-image tags, e.g. GQA's location = indoors
  Provenance provenance;

  bool operator==(const SceneGraph&) const = default;
  bool hasTriplet(const Triplet& t) const;
  /** Adds t unless present; returns whether it was added. */
  bool addTriplet(const Triplet& t);
  /** Removes an object and its triplets; the later objects' indices (in the triplets too) shift down by one. */
  void removeObject(int object);
};

/** The object's number among the image's objects of its class, 1-based (the "2" of "chair 2"): the one
 *  numbering that every message, table and picker uses (objectLabel, Reasoner::objectName). */
int objectNumber(const SceneGraph& image, int object);

}  // namespace ogsgg
