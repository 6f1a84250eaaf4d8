#include "core/curate/annotation_diff.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "core/curate/annotator_groups.h"

namespace ogsgg {

const char* differenceKindName(ImageDifference::Kind k) {
  switch (k) {
    case ImageDifference::Kind::BoxOnlyMine: return "box only mine";
    case ImageDifference::Kind::BoxOnlyTheirs: return "box only theirs";
    case ImageDifference::Kind::ClassDiffers: return "class differs";
    case ImageDifference::Kind::TripletsOnlyMine: return "triplets only mine";
    case ImageDifference::Kind::TripletsOnlyTheirs: return "triplets only theirs";
    case ImageDifference::Kind::PredicatesDiffer: return "predicates differ";
  }
  return "";
}

AnnotationComparer::AnnotationComparer(const Ontology& ontology, Semantics semantics, double iou) : m_ontology(ontology), m_semantics(semantics), m_iou(iou) {}

namespace {

std::string boxKey(const Box& b) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%.0f,%.0f,%.0f,%.0f", b.x, b.y, b.w, b.h);
  return buf;
}

}  // namespace

AnnotationComparison AnnotationComparer::compare(const SceneGraph& mine, const Vocabulary& myClasses, const Vocabulary& myPredicates, const SceneGraph& theirs,
                                            const Vocabulary& theirClasses, const Vocabulary& theirPredicates) const {
  // One vocabulary: mine, then their names I lack; their image on it.
  Vocabulary classes = myClasses, predicates = myPredicates;
  SceneGraph their = theirs;
  for (SceneObject& o : their.objects) o.cls = classes.add(theirClasses.name(o.cls));
  for (Triplet& t : their.triplets) t.p = predicates.add(theirPredicates.name(t.p));
  if (!m_axioms || !(m_classes == classes) || !(m_predicates == predicates)) {
    m_axioms = std::make_shared<const PredicateAxioms>(m_ontology, classes, predicates, m_semantics);
    m_classes = classes;
    m_predicates = predicates;
  }
  const PredicateAxioms& axioms = *m_axioms;
  AnnotationComparison c;
  c.matches = matchBoxes(mine.objects, their.objects, m_iou, false);
  const PairCounts counts = comparePair(mine, their, axioms, m_iou, false);
  c.boxF1 = counts.boxF1();
  c.tripletF1 = counts.tripletF1(true);
  std::vector<int> theirOf(mine.objects.size(), -1), mineOf(their.objects.size(), -1);
  for (const BoxMatch& m : c.matches) theirOf[static_cast<size_t>(m.a)] = m.b, mineOf[static_cast<size_t>(m.b)] = m.a;
  auto myName = [&](int o) { return objectLabel(classes, mine, o); };
  auto theirName = [&](int o) { return objectLabel(classes, their, o) + " (theirs)"; };
  for (size_t i = 0; i < mine.objects.size(); ++i)
    if (theirOf[i] < 0) {
      ImageDifference d;
      d.kind = ImageDifference::Kind::BoxOnlyMine;
      d.mine = static_cast<int>(i);
      d.key = "box-mine|" + classes.name(mine.objects[i].cls) + "|" + boxKey(mine.objects[i].box);
      d.text = myName(d.mine) + ": only mine";
      c.differences.push_back(std::move(d));
    }
  for (size_t j = 0; j < their.objects.size(); ++j) {
    if (mineOf[j] < 0) {
      ImageDifference d;
      d.kind = ImageDifference::Kind::BoxOnlyTheirs;
      d.theirs = static_cast<int>(j);
      d.key = "box-theirs|" + std::to_string(j);
      d.text = theirName(d.theirs) + ": only theirs";
      c.differences.push_back(std::move(d));
    } else if (const int i = mineOf[j]; mine.objects[static_cast<size_t>(i)].cls != their.objects[j].cls) {
      ImageDifference d;
      d.kind = ImageDifference::Kind::ClassDiffers;
      d.mine = i;
      d.theirs = static_cast<int>(j);
      d.key = "class|" + std::to_string(j) + "|" + classes.name(their.objects[j].cls) + "|" + classes.name(mine.objects[static_cast<size_t>(i)].cls);
      d.text = myName(i) + ": mine " + classes.name(mine.objects[static_cast<size_t>(i)].cls) + ", theirs " + classes.name(their.objects[j].cls);
      c.differences.push_back(std::move(d));
    }
  }
  // Triplets on matched boxes, pair by pair (either direction), each side against what the other's imply.
  Statements my, theirsOnMine;
  for (const Triplet& t : mine.triplets) my.insert(t);
  for (const Triplet& t : their.triplets) {
    const int s = mineOf[static_cast<size_t>(t.s)], o = mineOf[static_cast<size_t>(t.o)];
    if (s >= 0 && o >= 0) theirsOnMine.insert({s, t.p, o});
  }
  const Statements impliedMine = axioms.close(my), impliedTheirs = axioms.close(theirsOnMine);
  // A pair differs when one side states something of it the other's triplets do not imply. Its two sides: my
  // triplets of the pair their triplets do not imply, and theirs that the rest of mine (without those) do not imply
  // ("sitting on" against their "on": taking theirs replaces the one with the other).
  auto pairOf = [](int a, int b) { return std::pair<int, int>{std::min(a, b), std::max(a, b)}; };
  std::set<std::pair<int, int>> differing;
  for (const Triplet& t : mine.triplets)
    if (theirOf[static_cast<size_t>(t.s)] >= 0 && theirOf[static_cast<size_t>(t.o)] >= 0 && !impliedTheirs.count(t)) differing.insert(pairOf(t.s, t.o));
  for (const Triplet& t : theirsOnMine)
    if (!impliedMine.count(t)) differing.insert(pairOf(t.s, t.o));
  std::map<std::pair<int, int>, ImageDifference> byPair;
  for (const std::pair<int, int>& pair : differing) {
    ImageDifference& d = byPair[pair];
    Statements rest;
    for (const Triplet& t : mine.triplets) {
      if (pairOf(t.s, t.o) != pair) continue;
      if (impliedTheirs.count(t)) rest.insert(t);
      else d.myTriplets.push_back(t);
    }
    const Statements impliedRest = axioms.close(rest);
    for (size_t k = 0; k < theirs.triplets.size(); ++k) {
      const Triplet& t = theirs.triplets[k];
      const int a = mineOf[static_cast<size_t>(t.s)], b = mineOf[static_cast<size_t>(t.o)];
      if (a < 0 || b < 0 || pairOf(a, b) != pair || impliedRest.count({a, their.triplets[k].p, b})) continue;
      d.theirTriplets.push_back(t);
      d.theirsOnMine.push_back({a, t.p, b});
    }
  }
  auto said = [&](const std::vector<Triplet>& ts, bool theirsSide) {
    std::string out;
    for (const Triplet& t : ts)
      out += (out.empty() ? "" : "; ") + (theirsSide ? myName(t.s) + " " + theirPredicates.name(t.p) + " " + myName(t.o)
                                                     : myName(t.s) + " " + myPredicates.name(t.p) + " " + myName(t.o));
    return out;
  };
  for (auto& [pair, d] : byPair) {
    d.s = pair.first;
    d.o = pair.second;
    const bool m = !d.myTriplets.empty(), t = !d.theirTriplets.empty();
    d.kind = m && t ? ImageDifference::Kind::PredicatesDiffer : m ? ImageDifference::Kind::TripletsOnlyMine : ImageDifference::Kind::TripletsOnlyTheirs;
    // Keyed by their indices (they do not move) and names.
    std::vector<std::string> a, b;
    for (const Triplet& x : d.myTriplets)
      a.push_back(std::to_string(theirOf[static_cast<size_t>(x.s)]) + " " + myPredicates.name(x.p) + " " + std::to_string(theirOf[static_cast<size_t>(x.o)]));
    for (const Triplet& x : d.theirTriplets) b.push_back(std::to_string(x.s) + " " + theirPredicates.name(x.p) + " " + std::to_string(x.o));
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    d.key = "triplets|";
    for (const auto& x : a) d.key += x + ";";
    d.key += "|";
    for (const auto& x : b) d.key += x + ";";
    d.text = d.kind == ImageDifference::Kind::PredicatesDiffer ? myName(d.s) + " – " + myName(d.o) + ": mine " + said(d.myTriplets, false) + "; theirs " +
                                                                  said(d.theirsOnMine, true)
             : m ? "only mine: " + said(d.myTriplets, false)
                 : "only theirs: " + said(d.theirsOnMine, true);
    c.differences.push_back(std::move(d));
  }
  return c;
}

namespace {

void removeTriplets(SceneGraph& g, const std::vector<Triplet>& ts) {
  g.triplets.erase(std::remove_if(g.triplets.begin(), g.triplets.end(), [&](const Triplet& t) { return std::find(ts.begin(), ts.end(), t) != ts.end(); }),
                   g.triplets.end());
}

}  // namespace

SceneGraph settleDifference(const SceneGraph& mine, Vocabulary& myClasses, Vocabulary& myPredicates, const SceneGraph& theirs,
                            const Vocabulary& theirClasses, const Vocabulary& theirPredicates, const ImageDifference& d, SettleChoice choice) {
  SceneGraph g = mine;
  using K = ImageDifference::Kind;
  const bool takeTheirs = choice == SettleChoice::Theirs || choice == SettleChoice::Both;
  const bool dropMine = choice == SettleChoice::Theirs || choice == SettleChoice::Neither;
  auto addTheirBox = [&] {
    const SceneObject& o = theirs.objects.at(static_cast<size_t>(d.theirs));
    g.objects.push_back({myClasses.add(theirClasses.name(o.cls)), o.box, std::nullopt});
  };
  auto addTheirTriplets = [&] {
    for (const Triplet& t : d.theirsOnMine) g.addTriplet({t.s, myPredicates.add(theirPredicates.name(t.p)), t.o});
  };
  switch (d.kind) {
    case K::BoxOnlyMine:
      if (dropMine) g.removeObject(d.mine);
      break;
    case K::BoxOnlyTheirs:
      if (takeTheirs) addTheirBox();
      break;
    case K::ClassDiffers:
      if (choice == SettleChoice::Theirs)
        g.objects.at(static_cast<size_t>(d.mine)).cls = myClasses.add(theirClasses.name(theirs.objects.at(static_cast<size_t>(d.theirs)).cls));
      else if (choice == SettleChoice::Both)
        addTheirBox();
      else if (choice == SettleChoice::Neither)
        g.removeObject(d.mine);
      break;
    case K::TripletsOnlyMine:
    case K::TripletsOnlyTheirs:
    case K::PredicatesDiffer:
      if (dropMine) removeTriplets(g, d.myTriplets);
      if (takeTheirs) addTheirTriplets();
      break;
  }
  return g;
}

}  // namespace ogsgg
