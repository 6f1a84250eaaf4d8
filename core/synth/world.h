#pragma once
// The latent 3D world of a synthetic scene (OG-SGG's sample data and benchmark bench): a room or a
// street seen by a pinhole camera; objects are 3D boxes with a class and a support; true relations
// come from the geometry. core/synth never needs images to be stored: scenes and renders are
// deterministic for (profile, seed, index).

#include <string>
#include <vector>

#include "core/scene/scene_graph.h"

namespace ogsgg::synth {

inline constexpr int kWidth = 640, kHeight = 480;

/** How an object sits in the world; decides its relations and how it is drawn. */
enum class Kind {
  Person, Seat, Surface, Small, Wall, Floor, Clothing, Vehicle, Animal, Ground, Tall,
  Part,     // a part of another object (a head, a tire, a roof): drawn on it, never free-standing
  Backdrop  // sky, wall, ceiling: behind everything, in no depth relation
};

struct ClassInfo {
  std::string name;
  Kind kind;
  double w, h, d;       // typical size in metres
  unsigned rgb;         // base colour
};

struct Object3 {
  int cls = -1;          // index into the profile's class list
  double x = 0, y = 0, z = 0;  // centre-bottom, metres; camera at x = 0, height kCameraHeight, looking +z
  double w = 0, h = 0, d = 0;
  int support = -1;      // object it rests on, -1: floor / wall
  int heldBy = -1, seatedOn = -1, seatedAt = -1, wornBy = -1, ridden = -1;
  int partOf = -1, inside = -1, above = -1;  // vg-like only: a part of, within (a cloud in the sky), above
  unsigned colour = 0;   // drawn colour (class colour with variation)
  Box box;               // projected, clipped 2D box
  double depth = 0;      // distance to the camera, for drawing order and in front of / behind
  double visible = 1;    // fraction of the box not hidden by nearer objects
};

struct World {
  bool outdoor = false;
  double wallZ = 8;          // back wall (indoors) or horizon distance
  unsigned wallRgb = 0, floorRgb = 0;
  std::vector<Object3> objects;
};

inline constexpr double kCameraHeight = 1.5, kFocal = 560, kHorizonV = 200;

/** Projects every object to its 2D box and depth, then estimates visibility (back-to-front painting). */
void project(World& world);

}  // namespace ogsgg::synth
