#include "core/synth/scene_generator.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "core/synth/vg_annotation.h"

namespace ogsgg::synth {
namespace {

bool shownEnough(const Object3& o) { return o.visible >= 0.2 && o.box.w >= 3 && o.box.h >= 3; }

double overlap(const Box& a, const Box& b) {
  const double w = std::min(a.x + a.w, b.x + b.w) - std::max(a.x, b.x), h = std::min(a.y + a.h, b.y + b.h) - std::max(a.y, b.y);
  if (w <= 0 || h <= 0) return 0;
  return w * h / std::max(1.0, std::min(a.w * a.h, b.w * b.h));
}

}  // namespace

std::vector<TrueRelation> trueRelations(const World& world, Profile profile) {
  std::vector<TrueRelation> out;
  const auto& classes = classesOf(profile);
  auto kind = [&](int i) { return classes[static_cast<size_t>(world.objects[static_cast<size_t>(i)].cls)].kind; };
  const int n = static_cast<int>(world.objects.size());
  const bool rich = profile == Profile::VgLike;  // parts, backdrops and the relations only vg-like has
  std::set<std::pair<int, int>> linked;  // pairs already related by support, seat, hand or clothing
  auto link = [&](int a, int b, Rel r) {
    out.push_back({a, b, r});
    linked.insert({std::min(a, b), std::max(a, b)});
  };
  for (int i = 0; i < n; ++i) {
    const Object3& o = world.objects[static_cast<size_t>(i)];
    if (o.support >= 0) {
      const Kind sk = kind(o.support), ok = kind(i);
      if (ok == Kind::Person) link(i, o.support, Rel::StandingOn);
      else if (ok == Kind::Vehicle) link(i, o.support, Rel::ParkedOn);
      else if (rich && ok == Kind::Animal) link(i, o.support, Rel::StandingOn);
      else if (sk == Kind::Tall) link(i, o.support, Rel::HangingOn);
      else if (sk == Kind::Vehicle) link(i, o.support, Rel::AttachedTo);
      else if (classes[static_cast<size_t>(world.objects[static_cast<size_t>(o.support)].cls)].name == "bowl") link(i, o.support, Rel::In);
      else link(i, o.support, Rel::OnTopOf);
    }
    if (o.seatedOn >= 0) link(i, o.seatedOn, Rel::SittingOn);
    if (o.seatedAt >= 0) link(i, o.seatedAt, Rel::SittingAt);
    if (o.heldBy >= 0) link(o.heldBy, i, Rel::Holding);
    if (o.wornBy >= 0) link(o.wornBy, i, Rel::Wearing);
    if (o.ridden >= 0) link(i, o.ridden, Rel::Riding);
    if (o.partOf >= 0) link(i, o.partOf, Rel::PartOf);
    if (o.inside >= 0) link(i, o.inside, Rel::In);
    if (o.above >= 0) link(i, o.above, Rel::Above);
  }
  if (rich) {
    auto named = [&](int i, std::initializer_list<const char*> names) {
      const std::string& name = classes[static_cast<size_t>(world.objects[static_cast<size_t>(i)].cls)].name;
      return std::any_of(names.begin(), names.end(), [&](const char* x) { return name == x; });
    };
    for (int i = 0; i < n; ++i) {
      const Object3& o = world.objects[static_cast<size_t>(i)];
      if (o.heldBy >= 0 && named(i, {"food", "pizza", "apple", "banana", "orange", "sandwich", "vegetable", "cake", "donut", "carrot"})) out.push_back({o.heldBy, i, Rel::Eating});
      if (kind(i) != Kind::Person) continue;
      for (int j = 0; j < n; ++j) {
        const Object3& t = world.objects[static_cast<size_t>(j)];
        if (named(j, {"tv", "monitor", "laptop", "board", "picture"}) && std::hypot(o.x - t.x, o.z - t.z) < 3.5 && t.z > o.z - 0.5)
          out.push_back({i, j, Rel::LookingAt});
      }
    }
  }
  // Geometry between free-standing things: next to / near, and in front of / behind where boxes overlap.
  auto freeStanding = [&](int i) {
    const Object3& o = world.objects[static_cast<size_t>(i)];
    const Kind k = kind(i);
    return o.heldBy < 0 && o.wornBy < 0 && o.partOf < 0 && (o.support < 0 || k == Kind::Person || k == Kind::Vehicle) && k != Kind::Ground &&
           k != Kind::Wall && k != Kind::Backdrop && k != Kind::Part;
  };
  for (int a = 0; a < n; ++a)
    for (int b = a + 1; b < n; ++b) {
      if (linked.count({a, b})) continue;
      const Object3 &A = world.objects[static_cast<size_t>(a)], &B = world.objects[static_cast<size_t>(b)];
      if (!shownEnough(A) || !shownEnough(B)) continue;
      if (freeStanding(a) && freeStanding(b) && std::hypot(A.x - B.x, A.z - B.z) < 1.6 + (A.w + B.w) / 4)
        out.push_back({a, b, isVgLike(profile) && std::hypot(A.x - B.x, A.z - B.z) > 1.0 ? Rel::Near : Rel::NextTo});
      const double depthGap = A.depth - B.depth;
      if (std::abs(depthGap) > 0.4 && overlap(A.box, B.box) > 0.1 && kind(a) != Kind::Ground && kind(b) != Kind::Ground && kind(a) != Kind::Backdrop &&
          kind(b) != Kind::Backdrop) {
        const int nearer = depthGap < 0 ? a : b, farther = depthGap < 0 ? b : a;
        out.push_back({nearer, farther, Rel::InFrontOf});
      }
    }
  return out;
}

SceneGenerator::SceneGenerator(Profile profile, unsigned seed) : m_profile(profile), m_seed(seed) {}

Dataset SceneGenerator::emptyDataset() const {
  Dataset ds;
  for (const ClassInfo& c : classesOf(m_profile)) ds.classes.add(c.name);
  for (const std::string& p : predicatesOf(m_profile)) ds.predicates.add(p);
  return ds;
}

SynthScene SceneGenerator::scene(size_t index) const {
  // One generator per image, seeded by (seed, index): images can be made in any order, in parallel.
  // (vg-like-clean keeps the tag the vg-like profile had before issue 20: its images are unchanged.)
  const unsigned tag = m_profile == Profile::VgLikeClean ? 1u : m_profile == Profile::TeresaLike ? 2u : 3u;
  std::seed_seq seq{m_seed, static_cast<unsigned>(index), static_cast<unsigned>(index >> 32), tag};
  std::mt19937 rng(seq);
  SynthScene sc;
  sc.world = isVgLike(m_profile) ? vgLayout(rng, m_profile) : teresaLayout(rng);
  sc.relations = trueRelations(sc.world, m_profile);
  const Vocabulary predicates(predicatesOf(m_profile));

  // The annotated objects: those a person would see, in left-to-right order.
  std::vector<int> worldToScene(sc.world.objects.size(), -1);
  for (size_t i = 0; i < sc.world.objects.size(); ++i)
    if (shownEnough(sc.world.objects[i])) sc.shown.push_back(static_cast<int>(i));
  std::sort(sc.shown.begin(), sc.shown.end(), [&](int a, int b) {
    return sc.world.objects[static_cast<size_t>(a)].box.x < sc.world.objects[static_cast<size_t>(b)].box.x;
  });
  SceneGraph& g = sc.graph;
  g.id = std::to_string(index + 1);
  g.width = kWidth;
  g.height = kHeight;
  for (int w : sc.shown) {
    worldToScene[static_cast<size_t>(w)] = static_cast<int>(g.objects.size());
    g.objects.push_back({sc.world.objects[static_cast<size_t>(w)].cls, sc.world.objects[static_cast<size_t>(w)].box});
  }
  std::vector<TrueRelation> seen;
  for (const TrueRelation& r : sc.relations)
    if (worldToScene[static_cast<size_t>(r.s)] >= 0 && worldToScene[static_cast<size_t>(r.o)] >= 0) seen.push_back(r);
  std::uniform_real_distribution<double> u(0, 1);
  auto word = [&](Rel r) {
    const auto& ws = wordingsOf(m_profile, r);
    return *predicates.find(ws[std::uniform_int_distribution<size_t>(0, ws.size() - 1)(rng)]);
  };
  auto add = [&](int s, int o, int p) { g.addTriplet({worldToScene[static_cast<size_t>(s)], p, worldToScene[static_cast<size_t>(o)]}); };

  if (m_profile == Profile::TeresaLike) {
    // Dense and exact: every support, seat and hand; most proximity and depth relations; in either wording.
    for (const TrueRelation& r : seen) {
      switch (r.rel) {
        case Rel::OnTopOf:
          add(r.s, r.o, word(Rel::OnTopOf));
          if (u(rng) < 0.25) add(r.o, r.s, word(Rel::Below));
          break;
        case Rel::SittingOn: case Rel::SittingAt: case Rel::Holding: add(r.s, r.o, word(r.rel)); break;
        case Rel::NextTo: if (u(rng) < 0.95) (u(rng) < 0.5 ? add(r.s, r.o, word(Rel::NextTo)) : add(r.o, r.s, word(Rel::NextTo))); break;
        case Rel::InFrontOf: if (u(rng) < 0.85) (u(rng) < 0.5 ? add(r.s, r.o, word(Rel::InFrontOf)) : add(r.o, r.s, word(Rel::Behind))); break;
        default: break;
      }
    }
    return sc;
  }
  if (m_profile == Profile::VgLike) {
    annotateVgLike(std::move(seen), worldToScene, rng, g);
    return sc;
  }
  // vg-like-clean: a few of the true relations, spread over many objects, in any alias; some noise.
  std::shuffle(seen.begin(), seen.end(), rng);
  std::stable_sort(seen.begin(), seen.end(), [](const TrueRelation& a, const TrueRelation& b) {
    auto rank = [](Rel r) { return r == Rel::InFrontOf || r == Rel::NextTo || r == Rel::Near ? 1 : 0; };
    return rank(a.rel) < rank(b.rel);
  });
  const size_t want = std::min(seen.size(), static_cast<size_t>(std::max(1, std::poisson_distribution<int>(5.5)(rng))));
  std::set<int> used;
  for (size_t pass = 0; pass < 2 && g.triplets.size() < want; ++pass)
    for (const TrueRelation& r : seen) {
      if (g.triplets.size() >= want) break;
      if (pass == 0 && (used.count(r.s) || used.count(r.o))) continue;  // first pass: pairs of objects not yet annotated
      int s = r.s, o = r.o;
      Rel rel = r.rel;
      if (rel == Rel::OnTopOf && u(rng) < 0.15) { std::swap(s, o); rel = Rel::Below; }
      if (rel == Rel::InFrontOf && u(rng) < 0.4) { std::swap(s, o); rel = Rel::Behind; }
      if (rel == Rel::Wearing && u(rng) < 0.2) rel = Rel::Has;
      int p = word(rel);
      const double noise = u(rng);
      if (noise < 0.05) p = std::uniform_int_distribution<int>(0, predicates.size() - 1)(rng);  // a wrong word
      else if (noise < 0.08) std::swap(s, o);                                                  // backwards: breaks the ontology
      if (g.addTriplet({worldToScene[static_cast<size_t>(s)], p, worldToScene[static_cast<size_t>(o)]})) {
        used.insert(r.s);
        used.insert(r.o);
      }
    }
  return sc;
}

Dataset SceneGenerator::dataset(size_t images, const RunOptions& run) const {
  Dataset ds = emptyDataset();
  ds.images.resize(images);
  parallelFor(images, run, [&](size_t i) { ds.images[i] = scene(i).graph; });
  return ds;
}

}  // namespace ogsgg::synth
