// vg-like's richer scenes (issue 20): what VG-SGG annotators see and write about besides the furniture —
// people's heads, hands and jeans, cars' tires, buildings' roofs, the sky and its clouds, the floor, and
// more things indoors and out — added to a clean layout before projection.

#include <algorithm>
#include <cmath>

#include "core/synth/layout.h"

namespace ogsgg::synth {
namespace {

constexpr Profile P = Profile::VgLike;

double uni(std::mt19937& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
bool chance(std::mt19937& rng, double p) { return uni(rng, 0, 1) < p; }
const ClassInfo& infoOf(const World& w, int i) { return classesOf(P)[static_cast<size_t>(w.objects[static_cast<size_t>(i)].cls)]; }
bool is(const World& w, int i, const char* name) { return infoOf(w, i).name == name; }
int find(const World& w, const char* name) {
  for (size_t i = 0; i < w.objects.size(); ++i)
    if (is(w, static_cast<int>(i), name)) return static_cast<int>(i);
  return -1;
}

unsigned jitter(unsigned rgb, std::mt19937& rng) {
  unsigned out = 0;
  for (int shift = 0; shift <= 16; shift += 8) {
    const int c = static_cast<int>((rgb >> shift) & 0xFF) + std::uniform_int_distribution<int>(-18, 18)(rng);
    out |= static_cast<unsigned>(std::clamp(c, 0, 255)) << shift;
  }
  return out;
}

// A part (or worn thing) on the parent's front face: fx across its width (0..1), fy up its height, fw / fh its share.
// Each later part sits a little nearer the camera, so the smaller parts attached after a head stay visible.
int attach(World& w, const char* cls, int parent, double fx, double fy, double fw, double fh, std::mt19937& rng, bool worn = false) {
  const Object3 par = w.objects[static_cast<size_t>(parent)];
  const double order = static_cast<double>(w.objects.size() % 16);  // deterministic: depends on the scene alone
  Object3 o;
  o.cls = classIndex(P, cls);
  o.w = fw * par.w;
  o.h = fh * par.h;
  o.d = std::min(0.05, par.d * 0.1);
  o.x = par.x + (fx - 0.5) * par.w;
  o.y = par.y + fy * par.h;
  o.z = par.z - par.d / 2 - 0.02 - 0.01 * order;
  o.colour = jitter(classesOf(P)[static_cast<size_t>(o.cls)].rgb, rng);
  (worn ? o.wornBy : o.partOf) = parent;
  w.objects.push_back(o);
  return static_cast<int>(w.objects.size()) - 1;
}

void personDetails(World& w, int i, std::mt19937& rng) {
  if (w.objects[static_cast<size_t>(i)].seatedAt >= 0 && chance(rng, 0.2)) {  // eating at the table
    const Object3 p = w.objects[static_cast<size_t>(i)];
    const char* food = std::vector<const char*>{"sandwich", "donut", "pizza", "apple", "banana", "cake"}[std::uniform_int_distribution<size_t>(0, 5)(rng)];
    w.objects[static_cast<size_t>(place(w, P, food, p.x + 0.2, p.y + p.h * 0.55, p.z - 0.3, rng))].heldBy = i;
  }
  if (chance(rng, 0.8)) attach(w, "head", i, 0.5, 0.86, 0.36, 0.14, rng);
  if (chance(rng, 0.5)) attach(w, "hair", i, 0.5, 0.95, 0.38, 0.05, rng);
  if (chance(rng, 0.35)) attach(w, "face", i, 0.5, 0.86, 0.28, 0.1, rng);
  for (double side : {0.08, 0.92})
    if (chance(rng, 0.4)) attach(w, "hand", i, side, 0.42, 0.14, 0.06, rng);
  if (chance(rng, 0.35)) attach(w, "arm", i, chance(rng, 0.5) ? 0.12 : 0.88, 0.45, 0.16, 0.3, rng);
  if (chance(rng, 0.4)) attach(w, "leg", i, chance(rng, 0.5) ? 0.35 : 0.65, 0.0, 0.22, 0.45, rng);
  if (chance(rng, 0.15)) attach(w, "ear", i, 0.22, 0.87, 0.07, 0.04, rng);
  if (chance(rng, 0.1)) attach(w, "eye", i, 0.42, 0.9, 0.08, 0.02, rng);
  if (chance(rng, 0.15)) attach(w, "nose", i, 0.5, 0.87, 0.07, 0.035, rng);
  if (chance(rng, 0.08)) attach(w, "mouth", i, 0.5, 0.85, 0.1, 0.02, rng);
  if (chance(rng, 0.08)) attach(w, "neck", i, 0.5, 0.8, 0.16, 0.05, rng);
  if (chance(rng, 0.04)) attach(w, "finger", i, 0.08, 0.41, 0.05, 0.03, rng);
  const double legs = uni(rng, 0, 1);
  if (legs < 0.25) attach(w, "pants", i, 0.5, 0.02, 0.6, 0.45, rng, true);
  else if (legs < 0.45) attach(w, "jeans", i, 0.5, 0.02, 0.6, 0.45, rng, true);
  else if (legs < 0.55) attach(w, "shorts", i, 0.5, 0.3, 0.6, 0.18, rng, true);
  if (chance(rng, 0.25)) attach(w, chance(rng, 0.5) ? "sneaker" : "boot", i, 0.35, 0.0, 0.24, 0.06, rng, true);
  if (chance(rng, 0.12)) attach(w, chance(rng, 0.6) ? "cap" : "helmet", i, 0.5, 0.9, 0.42, 0.1, rng, true);
  if (chance(rng, 0.08)) attach(w, "coat", i, 0.5, 0.42, 0.95, 0.42, rng, true);
  if (chance(rng, 0.04)) attach(w, "glove", i, 0.08, 0.41, 0.14, 0.06, rng, true);
  if (chance(rng, 0.04)) attach(w, "tie", i, 0.5, 0.55, 0.1, 0.22, rng, true);
}

void thingDetails(World& w, int i, std::mt19937& rng) {
  const ClassInfo& info = infoOf(w, i);
  switch (info.kind) {
    case Kind::Vehicle:
      if (is(w, i, "bike") || is(w, i, "motorcycle")) {
        if (chance(rng, 0.5)) attach(w, "tire", i, 0.2, 0.0, 0.4, 0.6, rng);
        return;
      }
      for (double side : {0.18, 0.82})
        if (chance(rng, 0.45)) attach(w, "tire", i, side, 0.0, 0.2, 0.3, rng);
      if (chance(rng, 0.4)) attach(w, "windshield", i, 0.5, 0.6, 0.7, 0.25, rng);
      if (chance(rng, 0.25)) attach(w, "headlight", i, 0.15, 0.4, 0.12, 0.08, rng);
      if (chance(rng, 0.25)) attach(w, "license plate", i, 0.5, 0.22, 0.22, 0.08, rng);
      if (chance(rng, 0.15)) attach(w, "mirror", i, 0.04, 0.6, 0.08, 0.07, rng);
      return;
    case Kind::Tall:
      if (is(w, i, "building")) {
        for (int k = 0, n = std::uniform_int_distribution<int>(0, 3)(rng); k < n; ++k) attach(w, "window", i, uni(rng, 0.15, 0.85), uni(rng, 0.3, 0.8), 0.12, 0.1, rng);
        if (chance(rng, 0.4)) attach(w, "roof", i, 0.5, 0.92, 1.0, 0.08, rng);
        if (chance(rng, 0.25)) attach(w, "door", i, uni(rng, 0.3, 0.7), 0.0, 0.1, 0.22, rng);
        if (chance(rng, 0.15)) attach(w, "balcony", i, uni(rng, 0.2, 0.8), 0.45, 0.2, 0.07, rng);
        if (chance(rng, 0.15)) attach(w, "awning", i, uni(rng, 0.2, 0.8), 0.22, 0.3, 0.05, rng);
      } else if (is(w, i, "tree")) {
        if (chance(rng, 0.45)) attach(w, "leaf", i, uni(rng, 0.3, 0.7), 0.7, 0.15, 0.08, rng);
        if (chance(rng, 0.3)) attach(w, "branch", i, uni(rng, 0.3, 0.7), 0.55, 0.35, 0.06, rng);
        if (chance(rng, 0.45)) attach(w, "trunk", i, 0.5, 0.0, 0.14, 0.45, rng);
      } else if ((is(w, i, "cabinet") || is(w, i, "shelf")) && chance(rng, 0.35)) {
        attach(w, "drawer", i, 0.5, 0.2, 0.8, 0.18, rng);
      }
      return;
    case Kind::Animal:
      if (chance(rng, 0.45)) attach(w, "head", i, 0.12, 0.65, 0.3, 0.3, rng);
      if (chance(rng, 0.35)) attach(w, "leg", i, 0.3, 0.0, 0.12, 0.45, rng);
      if (chance(rng, 0.35)) attach(w, "tail", i, 0.95, 0.45, 0.08, 0.35, rng);
      if (chance(rng, 0.2)) attach(w, "ear", i, 0.1, 0.9, 0.08, 0.1, rng);
      if ((is(w, i, "horse") || is(w, i, "zebra")) && chance(rng, 0.3)) attach(w, "mane", i, 0.25, 0.7, 0.2, 0.25, rng);
      return;
    case Kind::Surface: case Kind::Seat:
      if (chance(rng, 0.2)) attach(w, "leg", i, 0.08, 0.0, 0.06, 0.9, rng);
      if (is(w, i, "desk") && chance(rng, 0.3)) attach(w, "drawer", i, 0.8, 0.55, 0.3, 0.2, rng);
      return;
    default: return;
  }
}

// Puts a thing on the top face of `support`.
int putOn(World& w, const char* cls, int support, std::mt19937& rng) {
  const Object3 s = w.objects[static_cast<size_t>(support)];
  const int i = place(w, P, cls, s.x + uni(rng, -0.3, 0.3) * s.w, s.y + s.h, s.z + uni(rng, -0.25, 0.25) * s.d, rng);
  w.objects[static_cast<size_t>(i)].support = support;
  return i;
}

void outdoorDetails(World& w, std::mt19937& rng) {
  const int sky = chance(rng, 0.85) ? place(w, P, "sky", 0, 4, w.wallZ, rng) : -1;
  if (sky >= 0)
    for (int k = 0, n = std::uniform_int_distribution<int>(0, 2)(rng); k < n; ++k) {
      const int cloud = place(w, P, "cloud", uni(rng, -15, 15), uni(rng, 10, 18), w.wallZ - 0.5, rng);
      w.objects[static_cast<size_t>(cloud)].inside = sky;
    }
  if (chance(rng, 0.12)) place(w, P, "mountain", uni(rng, -15, 15), 0, w.wallZ - 1, rng);
  else if (chance(rng, 0.1)) place(w, P, "hill", uni(rng, -15, 15), 0, w.wallZ - 1, rng);
  const int street = find(w, "street");
  if (chance(rng, 0.25)) {  // a field with grazing animals
    int grass = find(w, "grass");
    if (grass < 0) grass = place(w, P, "grass", uni(rng, -6, 6), 0, 14, rng);
    const Object3 g = w.objects[static_cast<size_t>(grass)];
    const char* species = std::vector<const char*>{"elephant", "giraffe", "zebra", "sheep", "cow", "bear", "horse"}[std::uniform_int_distribution<size_t>(0, 6)(rng)];
    for (int k = 0, n = std::uniform_int_distribution<int>(1, 3)(rng); k < n; ++k) {
      const int a = place(w, P, species, g.x + uni(rng, -3, 3), 0, uni(rng, 8, 18), rng);
      w.objects[static_cast<size_t>(a)].support = grass;
    }
  }
  if (street >= 0 && chance(rng, 0.25)) {
    const int v = place(w, P, chance(rng, 0.6) ? "truck" : "motorcycle", w.objects[static_cast<size_t>(street)].x + uni(rng, -2, 2), 0, uni(rng, 8, 20), rng);
    w.objects[static_cast<size_t>(v)].support = street;
  }
  if (chance(rng, 0.05)) place(w, P, "train", uni(rng, -8, 8), 0, uni(rng, 18, 28), rng);
  if (sky >= 0 && chance(rng, 0.08)) {
    const int flying = place(w, P, chance(rng, 0.4) ? "plane" : "kite", uni(rng, -10, 10), uni(rng, 8, 14), uni(rng, 20, 35), rng);
    w.objects[static_cast<size_t>(flying)].inside = sky;
    if (street >= 0) w.objects[static_cast<size_t>(flying)].above = street;
  }
  if (chance(rng, 0.08)) {
    const int water = place(w, P, "water", uni(rng, -6, 6), 0, 24, rng);
    if (chance(rng, 0.6)) w.objects[static_cast<size_t>(place(w, P, "boat", uni(rng, -4, 4), 0, uni(rng, 16, 24), rng))].support = water;
  }
  if (chance(rng, 0.05)) place(w, P, chance(rng, 0.5) ? "sand" : "snow", uni(rng, -6, 6), 0, 10, rng);
  if (chance(rng, 0.08)) place(w, P, "rock", uni(rng, -6, 6), 0, uni(rng, 6, 14), rng);
  if (const int pole = find(w, "pole"); pole >= 0 && chance(rng, 0.3)) {
    const Object3 pl = w.objects[static_cast<size_t>(pole)];
    w.objects[static_cast<size_t>(place(w, P, "flag", pl.x + 0.4, 2.6, pl.z - 0.05, rng))].support = pole;
  }
  for (size_t i = 0; i < w.objects.size(); ++i) {
    if (infoOf(w, static_cast<int>(i)).kind != Kind::Person || w.objects[i].support < 0) continue;
    const Object3 person = w.objects[i];
    if (chance(rng, 0.06)) {
      const int board = place(w, P, "skateboard", person.x, 0, person.z, rng);
      w.objects[i].ridden = board;
    } else if (chance(rng, 0.03)) {
      w.objects[static_cast<size_t>(place(w, P, "surfboard", person.x + 0.3, 0.3, person.z - 0.2, rng))].heldBy = static_cast<int>(i);
    }
  }
}

void indoorDetails(World& w, std::mt19937& rng) {
  if (chance(rng, 0.5)) place(w, P, "wall", 0, 0, w.wallZ + 0.01, rng);
  if (chance(rng, 0.1)) place(w, P, "ceiling", 0, 2.9, w.wallZ / 2, rng);
  if (chance(rng, 0.5)) {
    const int floor = place(w, P, "floor", 0, 0, w.wallZ / 2, rng);
    for (size_t i = 0; i < w.objects.size(); ++i) {
      Object3& o = w.objects[i];
      const Kind k = infoOf(w, static_cast<int>(i)).kind;
      if (o.support < 0 && o.seatedOn < 0 && o.heldBy < 0 && o.y == 0 && static_cast<int>(i) != floor &&
          (k == Kind::Person || k == Kind::Seat || k == Kind::Surface || k == Kind::Floor || k == Kind::Tall || k == Kind::Animal))
        o.support = floor;
    }
    if (chance(rng, 0.15)) w.objects[static_cast<size_t>(place(w, P, "tile", uni(rng, -2, 2), 0, uni(rng, 2, 4), rng))].support = floor;
    if (chance(rng, 0.12)) w.objects[static_cast<size_t>(place(w, P, "basket", uni(rng, -3, 3), 0, uni(rng, 3, 6), rng))].support = floor;
  }
  const int table = [&] {
    for (const char* t : {"table", "desk", "counter"})
      if (const int i = find(w, t); i >= 0) return i;
    return -1;
  }();
  if (table >= 0) {
    if (chance(rng, 0.4)) putOn(w, std::vector<const char*>{"orange", "vegetable", "napkin", "candle", "spoon", "sandwich", "cake", "donut", "carrot", "newspaper"}[std::uniform_int_distribution<size_t>(0, 9)(rng)], table, rng);
    if (is(w, table, "desk") && chance(rng, 0.6)) {
      putOn(w, "monitor", table, rng);
      if (chance(rng, 0.7)) putOn(w, "keyboard", table, rng);
    }
    if (is(w, table, "counter") && chance(rng, 0.4)) {
      const int sink = putOn(w, "sink", table, rng);
      if (chance(rng, 0.5)) attach(w, "faucet", sink, 0.5, 0.5, 0.15, 0.9, rng);
    }
    if (chance(rng, 0.2)) {
      const Object3 t = w.objects[static_cast<size_t>(table)];
      w.objects[static_cast<size_t>(place(w, P, "light", t.x, 2.4, t.z, rng))].above = table;
    }
  }
  if (const int sofa = find(w, "sofa"); sofa >= 0) {
    if (chance(rng, 0.3)) putOn(w, "remote", sofa, rng);
    if (chance(rng, 0.4)) {
      const int cabinet = place(w, P, "cabinet", uni(rng, -2, 2), 0, w.wallZ - 0.6, rng);
      putOn(w, "tv", cabinet, rng);
    }
  }
  if (chance(rng, 0.08)) place(w, P, "board", uni(rng, -2.5, 2.5), 1.0, w.wallZ - 0.02, rng);
  if (chance(rng, 0.05)) place(w, P, "toilet", uni(rng, -2.5, 2.5), 0, uni(rng, 3, 5), rng);
  if (const int cabinet = find(w, "cabinet"); cabinet >= 0 && chance(rng, 0.15)) {
    const Object3 c = w.objects[static_cast<size_t>(cabinet)];
    w.objects[static_cast<size_t>(place(w, P, "towel", c.x, c.h * 0.5, c.z - c.d / 2 - 0.03, rng))].support = cabinet;
  }
}

}  // namespace

void addVgDetails(World& w, std::mt19937& rng) {
  if (w.outdoor) outdoorDetails(w, rng);
  else indoorDetails(w, rng);
  // Parts last, so the things added above get theirs too.
  const int n = static_cast<int>(w.objects.size());
  for (int i = 0; i < n; ++i) {
    if (infoOf(w, i).kind == Kind::Person) personDetails(w, i, rng);
    else thingDetails(w, i, rng);
  }
}

}  // namespace ogsgg::synth
