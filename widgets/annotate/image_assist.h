#pragma once
// What model assistance leaves on an image for the annotator to review, beside the annotation itself:
// a detector's proposals (not annotations until accepted), the triplet suggestions already rejected
// (not offered again), and the differences from a second annotation already settled. Part of each undo
// step, so accepting, rejecting and settling are undone like any edit.

#include <set>
#include <string>
#include <vector>

#include "core/scene/scene_graph.h"

namespace ogsgg {

struct Proposal {
  std::string className;      // the dataset class it would get; empty: the detector's class maps to none
  std::string detectorLabel;  // what the detector called it
  float confidence = 0;
  Box box;
  bool operator==(const Proposal&) const = default;
};

struct ImageAssist {
  std::vector<Proposal> proposals;    // most confident first
  std::set<Triplet> rejected;         // rejected triplet suggestions (object indices of the image)
  std::set<std::string> settled;      // differences from a compared annotation the lead settled (ImageDifference::key)
  bool operator==(const ImageAssist&) const = default;
};

/** What the canvas draws for review: the image's proposals as dashed boxes, suggestions as ghost arrows. */
struct CanvasReview {
  std::vector<Proposal> proposals;
  struct Edge {
    Triplet triplet;
    std::string predicate;
  };
  std::vector<Edge> suggestions;
  int current = -1;  // flat: proposals first, then suggestions; −1 none
};

/** What the canvas draws of a second annotation under comparison (the Compare panel): their boxes I lack, my boxes
    they lack, and their triplets I lack or whose predicates differ from mine (on my objects); the current
    difference's stand out. Drawn only over image `image`. */
struct CanvasComparison {
  int image = -1;
  struct TheirBox {
    Box box;
    std::string label;
    bool current = false;
  };
  std::vector<TheirBox> theirs;
  std::vector<int> mineOnly;
  struct Edge {
    Triplet triplet;  // my objects; the predicate is not used
    std::string label;
    bool current = false;
  };
  std::vector<Edge> edges;
};

}  // namespace ogsgg
