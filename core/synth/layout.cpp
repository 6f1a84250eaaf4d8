#include "core/synth/layout.h"

#include <algorithm>
#include <cmath>

namespace ogsgg::synth {
namespace {

double uniform(std::mt19937& rng, double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }
bool chance(std::mt19937& rng, double p) { return uniform(rng, 0, 1) < p; }
template <typename T>
const T& pick(std::mt19937& rng, const std::vector<T>& v) {
  return v[std::uniform_int_distribution<size_t>(0, v.size() - 1)(rng)];
}

unsigned vary(unsigned rgb, std::mt19937& rng, int amount) {
  unsigned out = 0;
  for (int shift = 0; shift <= 16; shift += 8) {
    const int c = static_cast<int>((rgb >> shift) & 0xFF) + std::uniform_int_distribution<int>(-amount, amount)(rng);
    out |= static_cast<unsigned>(std::clamp(c, 0, 255)) << shift;
  }
  return out;
}

// Puts a small object on top of `support`, somewhere on its top face.
int putOn(World& w, Profile p, const std::string& cls, int support, std::mt19937& rng) {
  const Object3& s = w.objects[static_cast<size_t>(support)];
  const int i = place(w, p, cls, s.x + uniform(rng, -0.35, 0.35) * s.w, s.y + s.h, s.z + uniform(rng, -0.3, 0.3) * s.d, rng);
  w.objects[static_cast<size_t>(i)].support = support;
  return i;
}

// Puts an object in a person's hand, towards the camera.
int putInHand(World& w, Profile p, const std::string& cls, int person, std::mt19937& rng) {
  const Object3& s = w.objects[static_cast<size_t>(person)];
  const int i = place(w, p, cls, s.x + (chance(rng, 0.5) ? 0.22 : -0.22), s.y + s.h * 0.55, s.z - 0.3, rng);
  w.objects[static_cast<size_t>(i)].heldBy = person;
  return i;
}

// A person seated on `chair` at `table` (or no table).
int seat(World& w, Profile p, const std::string& cls, int chair, int table, std::mt19937& rng) {
  const Object3& c = w.objects[static_cast<size_t>(chair)];
  const int i = place(w, p, cls, c.x, 0, c.z + 0.02, rng, 0.78);  // seated: lower than standing, behind the chair back
  Object3& o = w.objects[static_cast<size_t>(i)];
  o.seatedOn = chair;
  o.seatedAt = table;
  return i;
}

}  // namespace

int place(World& world, Profile profile, const std::string& cls, double x, double y, double z, std::mt19937& rng, double scale) {
  const int c = classIndex(profile, cls);
  const ClassInfo& info = classesOf(profile)[static_cast<size_t>(c)];
  Object3 o;
  o.cls = c;
  const double j = uniform(rng, 0.9, 1.1) * scale;
  o.w = info.w * j;
  o.h = info.h * j;
  o.d = info.d * j;
  o.x = x;
  o.y = y;
  o.z = z;
  o.colour = vary(info.rgb, rng, 22);
  world.objects.push_back(o);
  return static_cast<int>(world.objects.size()) - 1;
}

World teresaLayout(std::mt19937& rng) {
  const Profile P = Profile::TeresaLike;
  World w;
  w.wallZ = uniform(rng, 7.0, 9.0);
  w.wallRgb = vary(0xe8dcc8, rng, 15);
  w.floorRgb = vary(0x9a8a78, rng, 15);
  // The back wall: windows, a door or an entrance, sometimes a whiteboard.
  const int windows = std::uniform_int_distribution<int>(1, 2)(rng);
  for (int k = 0; k < windows; ++k) place(w, P, "window", uniform(rng, -3.0, 3.0), 1.0, w.wallZ, rng);
  if (chance(rng, 0.6)) place(w, P, chance(rng, 0.7) ? "door" : "entrance", uniform(rng, -3.2, 3.2), 0, w.wallZ, rng);
  if (chance(rng, 0.35)) place(w, P, "whiteboard", uniform(rng, -2.5, 2.5), 0.9, w.wallZ - 0.02, rng);
  // Tables with chairs around them; people seated; things on the tables and in hands.
  const int tables = chance(rng, 0.7) ? 2 : 1;
  std::vector<double> xs = tables == 2 ? std::vector<double>{uniform(rng, -2.3, -1.0), uniform(rng, 1.0, 2.3)} : std::vector<double>{uniform(rng, -1, 1)};
  const std::vector<std::string> items{"cup", "cup", "paper", "food", "pen", "camera"};
  for (int t = 0; t < tables; ++t) {
    const int table = place(w, P, "table", xs[static_cast<size_t>(t)], 0, uniform(rng, 3.0, w.wallZ - 2.2), rng);
    const Object3 tb = w.objects[static_cast<size_t>(table)];
    std::vector<std::pair<double, double>> sides{{tb.x, tb.z - 0.7}, {tb.x, tb.z + 0.7}, {tb.x - 0.85, tb.z}, {tb.x + 0.85, tb.z}};
    std::shuffle(sides.begin(), sides.end(), rng);
    const int chairs = std::uniform_int_distribution<int>(2, 3)(rng);
    for (int c = 0; c < chairs; ++c) {
      const int chair = place(w, P, "chair", sides[static_cast<size_t>(c)].first, 0, sides[static_cast<size_t>(c)].second, rng);
      if (chance(rng, 0.65)) {
        const int person = seat(w, P, "person", chair, table, rng);
        if (chance(rng, 0.4)) putInHand(w, P, pick(rng, std::vector<std::string>{"cup", "paper", "pen"}), person, rng);
      }
    }
    const int onTable = std::uniform_int_distribution<int>(1, 2)(rng);
    for (int k = 0; k < onTable; ++k) putOn(w, P, pick(rng, items), table, rng);
  }
  // A counter with an appliance along a side wall.
  if (chance(rng, 0.5)) {
    const int counter = place(w, P, "counter", chance(rng, 0.5) ? -2.8 : 2.8, 0, w.wallZ - 0.9, rng);
    if (chance(rng, 0.8)) {
      const int appliance = putOn(w, P, "appliance", counter, rng);
      if (chance(rng, 0.3)) putOn(w, P, "cup", appliance, rng);
    }
    if (chance(rng, 0.5)) putOn(w, P, "cup", counter, rng);
  }
  // Plants by the wall; someone standing with a walking frame.
  const int plants = std::uniform_int_distribution<int>(0, 1)(rng);
  for (int k = 0; k < plants; ++k) place(w, P, "plant", uniform(rng, -3.3, 3.3), 0, w.wallZ - uniform(rng, 0.4, 1.2), rng);
  if (chance(rng, 0.45)) {
    const double x = uniform(rng, -2.0, 2.0), z = uniform(rng, 2.2, 4.0);
    const int person = place(w, P, "person", x, 0, z, rng);
    if (chance(rng, 0.6)) place(w, P, "walking frame", x, 0, z - 0.45, rng);
    else if (chance(rng, 0.5)) putInHand(w, P, "cup", person, rng);
  }
  project(w);
  return w;
}

World vgLayout(std::mt19937& rng, Profile profile) {
  const Profile P = profile;  // vg-like's class list starts with vg-like-clean's: the same indices
  World w;
  const double r = uniform(rng, 0, 1);
  const std::vector<std::string> people{"man", "woman", "person", "boy", "girl", "child", "man", "woman"};
  auto dress = [&](int person) {
    const Object3 p = w.objects[static_cast<size_t>(person)];
    if (chance(rng, 0.7)) {
      const int s = place(w, P, chance(rng, 0.7) ? "shirt" : "jacket", p.x, p.y + p.h * 0.45, p.z - 0.05, rng, p.h / 1.7);
      w.objects[static_cast<size_t>(s)].wornBy = person;
    }
    if (chance(rng, 0.3)) {
      const int h = place(w, P, chance(rng, 0.7) ? "hat" : "glasses", p.x, p.y + p.h * 0.9, p.z - 0.05, rng, p.h / 1.7);
      w.objects[static_cast<size_t>(h)].wornBy = person;
    }
  };
  if (r < 0.6) {  // indoors: dining room, kitchen, living room, office
    w.wallZ = uniform(rng, 6.0, 9.0);
    w.wallRgb = vary(pick(rng, std::vector<unsigned>{0xe8dcc8, 0xd8e0e8, 0xf0e6d0, 0xdcd0e0}), rng, 15);
    w.floorRgb = vary(pick(rng, std::vector<unsigned>{0x9a8a78, 0x7a5a40, 0xb0a898}), rng, 15);
    for (int k = 0, n = std::uniform_int_distribution<int>(0, 2)(rng); k < n; ++k) {
      const int win = place(w, P, "window", uniform(rng, -3.0, 3.0), 1.0, w.wallZ, rng);
      if (chance(rng, 0.3)) place(w, P, "curtain", w.objects[static_cast<size_t>(win)].x, 0.6, w.wallZ - 0.05, rng);
    }
    if (chance(rng, 0.4)) place(w, P, pick(rng, std::vector<std::string>{"picture", "clock", "sign"}), uniform(rng, -3, 3), 1.5, w.wallZ, rng);
    if (chance(rng, 0.4)) place(w, P, "door", uniform(rng, -3.2, 3.2), 0, w.wallZ, rng);
    if (chance(rng, 0.3)) place(w, P, pick(rng, std::vector<std::string>{"shelf", "cabinet"}), uniform(rng, -3, 3), 0, w.wallZ - 0.3, rng);
    const bool living = chance(rng, 0.35);
    const std::vector<std::string> tableThings =
        living ? std::vector<std::string>{"laptop", "book", "cup", "lamp", "phone", "vase", "box"}
               : std::vector<std::string>{"plate", "cup", "mug", "bowl", "bottle", "glass", "fork", "knife", "pizza", "food", "apple", "banana", "paper"};
    const int table = place(w, P, living ? "table" : pick(rng, std::vector<std::string>{"table", "table", "desk", "counter"}), uniform(rng, -1.5, 1.5), 0,
                            uniform(rng, 3.0, w.wallZ - 2.0), rng);
    for (int k = 0, n = std::uniform_int_distribution<int>(3, 6)(rng); k < n; ++k) {
      const int thing = putOn(w, P, pick(rng, tableThings), table, rng);
      if (w.objects[static_cast<size_t>(thing)].cls == classIndex(P, "plate") && chance(rng, 0.6)) putOn(w, P, pick(rng, std::vector<std::string>{"food", "pizza"}), thing, rng);
    }
    const Object3 tb = w.objects[static_cast<size_t>(table)];
    if (living) {
      const int sofa = place(w, P, "sofa", tb.x + uniform(rng, -0.5, 0.5), 0, tb.z + 1.3, rng);
      if (chance(rng, 0.6)) putOn(w, P, "pillow", sofa, rng);
      if (chance(rng, 0.6)) dress(seat(w, P, pick(rng, people), sofa, -1, rng));
      if (chance(rng, 0.3)) putOn(w, P, chance(rng, 0.5) ? "dog" : "cat", sofa, rng);
    } else {
      for (double dx : {-0.8, 0.8}) {
        if (!chance(rng, 0.7)) continue;
        const int chair = place(w, P, "chair", tb.x + dx, 0, tb.z + uniform(rng, -0.2, 0.2), rng);
        if (chance(rng, 0.6)) {
          const int person = seat(w, P, pick(rng, people), chair, table, rng);
          dress(person);
          if (chance(rng, 0.4)) putInHand(w, P, pick(rng, std::vector<std::string>{"cup", "phone", "fork", "glass", "book"}), person, rng);
        }
      }
    }
    for (int k = 0, n = std::uniform_int_distribution<int>(0, 2)(rng); k < n; ++k) {
      const int person = place(w, P, pick(rng, people), uniform(rng, -2.5, 2.5), 0, uniform(rng, 2.0, 4.0), rng);
      dress(person);
      if (chance(rng, 0.4)) putInHand(w, P, pick(rng, std::vector<std::string>{"cup", "bag", "phone", "bottle", "umbrella"}), person, rng);
    }
    if (chance(rng, 0.4)) place(w, P, "plant", uniform(rng, -3.3, 3.3), 0, w.wallZ - 0.6, rng);
    if (chance(rng, 0.2)) place(w, P, chance(rng, 0.5) ? "dog" : "cat", uniform(rng, -2, 2), 0, uniform(rng, 2.5, 4), rng);
  } else {  // outdoors: a street with a sidewalk, cars, people, trees
    w.outdoor = true;
    w.wallZ = 40;
    w.wallRgb = vary(0x9cc8ec, rng, 15);  // sky
    w.floorRgb = vary(0x6a8a5a, rng, 15);
    const int street = place(w, P, "street", uniform(rng, -1.0, 1.0), 0, 16, rng);
    const int sidewalk = place(w, P, "sidewalk", chance(rng, 0.5) ? -4.5 : 4.5, 0, 16, rng);
    if (chance(rng, 0.6)) place(w, P, "building", uniform(rng, -8, 8), 0, uniform(rng, 22, 30), rng);
    if (chance(rng, 0.4)) place(w, P, "grass", uniform(rng, -8, 8), 0, 12, rng);
    for (int k = 0, n = std::uniform_int_distribution<int>(1, 3)(rng); k < n; ++k) place(w, P, "tree", uniform(rng, -9, 9), 0, uniform(rng, 12, 24), rng);
    if (chance(rng, 0.5)) {
      const int pole = place(w, P, "pole", w.objects[static_cast<size_t>(sidewalk)].x, 0, uniform(rng, 6, 12), rng);
      if (chance(rng, 0.7)) {
        const Object3 pl = w.objects[static_cast<size_t>(pole)];
        const int sign = place(w, P, "sign", pl.x, 2.2, pl.z - 0.1, rng);
        w.objects[static_cast<size_t>(sign)].support = pole;
      }
    }
    for (int k = 0, n = std::uniform_int_distribution<int>(1, 3)(rng); k < n; ++k) {
      const int car = place(w, P, chance(rng, 0.8) ? "car" : "bus", w.objects[static_cast<size_t>(street)].x + uniform(rng, -2.5, 2.5), 0,
                            uniform(rng, 7, 20), rng);
      w.objects[static_cast<size_t>(car)].support = street;
      if (chance(rng, 0.5)) {
        const Object3 c = w.objects[static_cast<size_t>(car)];
        const int wheel = place(w, P, "wheel", c.x - c.w / 2, 0, c.z - c.d / 3, rng);
        w.objects[static_cast<size_t>(wheel)].support = car;
      }
    }
    for (int k = 0, n = std::uniform_int_distribution<int>(2, 4)(rng); k < n; ++k) {
      const int person = place(w, P, pick(rng, people), w.objects[static_cast<size_t>(sidewalk)].x + uniform(rng, -1, 1), 0, uniform(rng, 4, 10), rng);
      w.objects[static_cast<size_t>(person)].support = sidewalk;
      dress(person);
      if (chance(rng, 0.35)) putInHand(w, P, pick(rng, std::vector<std::string>{"umbrella", "bag", "phone", "bottle"}), person, rng);
      if (chance(rng, 0.2)) {
        const Object3 pr = w.objects[static_cast<size_t>(person)];
        place(w, P, "dog", pr.x + 0.6, 0, pr.z - 0.2, rng);
      }
    }
    if (chance(rng, 0.3)) {
      const int bike = place(w, P, chance(rng, 0.8) ? "bike" : "horse", uniform(rng, -2, 2), 0, uniform(rng, 5, 9), rng);
      const Object3 b = w.objects[static_cast<size_t>(bike)];
      const int rider = place(w, P, pick(rng, people), b.x, b.h * 0.5, b.z, rng);
      w.objects[static_cast<size_t>(rider)].ridden = bike;
      w.objects[static_cast<size_t>(bike)].support = street;
      dress(rider);
    }
    if (chance(rng, 0.3)) place(w, P, "fence", uniform(rng, -6, 6), 0, uniform(rng, 10, 16), rng);
    if (chance(rng, 0.2)) place(w, P, "bench", w.objects[static_cast<size_t>(sidewalk)].x, 0, uniform(rng, 5, 9), rng);
  }
  if (profile == Profile::VgLike) addVgDetails(w, rng);
  project(w);
  return w;
}

}  // namespace ogsgg::synth
