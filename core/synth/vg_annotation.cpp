#include "core/synth/vg_annotation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace ogsgg::synth {
namespace {

struct Word {
  const char* text;
  double weight;
};

// VG-SGG's predicates with their approximate share of its training triplets (per cent): the shape the
// generator aims at, and the weights of a wrongly worded triplet's predicate.
const std::vector<std::pair<std::string, double>>& vgSgg() {
  static const std::vector<std::pair<std::string, double>> p = {
      {"on", 31.0},         {"has", 16.0},        {"wearing", 13.0},   {"of", 9.0},          {"in", 6.0},
      {"near", 5.0},        {"with", 3.0},        {"behind", 2.4},     {"holding", 2.3},     {"above", 1.9},
      {"sitting on", 1.2},  {"wears", 1.1},       {"under", 1.0},      {"riding", 1.0},      {"in front of", 0.9},
      {"standing on", 0.8}, {"at", 0.6},          {"carrying", 0.5},   {"attached to", 0.5}, {"walking on", 0.5},
      {"over", 0.4},        {"for", 0.4},         {"looking at", 0.3}, {"watching", 0.3},    {"hanging from", 0.3},
      {"laying on", 0.3},   {"eating", 0.2},      {"and", 0.2},        {"belonging to", 0.2}, {"parked on", 0.2},
      {"using", 0.2},       {"covering", 0.2},    {"between", 0.2},    {"along", 0.2},       {"covered in", 0.1},
      {"part of", 0.1},     {"lying on", 0.1},    {"on back of", 0.1}, {"to", 0.1},          {"walking in", 0.1},
      {"mounted on", 0.1},  {"across", 0.1},      {"against", 0.1},    {"from", 0.1},        {"growing on", 0.1},
      {"painted on", 0.1},  {"playing", 0.1},     {"made of", 0.1},    {"says", 0.05},       {"flying in", 0.05},
  };
  return p;
}

// How each relation is worded, and how often (the weights need not sum to 1).
const std::map<Rel, std::vector<Word>>& wordings() {
  static const std::map<Rel, std::vector<Word>> w = {
      {Rel::OnTopOf, {{"on", 0.86}, {"sitting on", 0.03}, {"laying on", 0.03}, {"lying on", 0.01}, {"on back of", 0.01}, {"over", 0.02}, {"covering", 0.02}, {"against", 0.02}}},
      {Rel::Below, {{"under", 1.0}}},
      {Rel::InFrontOf, {{"in front of", 1.0}}},
      {Rel::Behind, {{"behind", 1.0}}},
      {Rel::NextTo, {{"near", 0.75}, {"with", 0.11}, {"and", 0.05}, {"between", 0.03}, {"along", 0.03}, {"against", 0.03}}},
      {Rel::Near, {{"near", 0.75}, {"with", 0.1}, {"and", 0.04}, {"between", 0.03}, {"along", 0.03}, {"across", 0.03}, {"to", 0.02}}},
      {Rel::Holding, {{"holding", 0.62}, {"carrying", 0.14}, {"with", 0.1}, {"using", 0.07}, {"has", 0.04}, {"playing", 0.03}}},
      {Rel::SittingOn, {{"sitting on", 0.5}, {"on", 0.3}, {"in", 0.2}}},
      {Rel::SittingAt, {{"at", 0.8}, {"near", 0.2}}},
      {Rel::Wearing, {{"wearing", 0.72}, {"wears", 0.08}, {"has", 0.08}, {"in", 0.06}, {"with", 0.05}, {"covered in", 0.01}}},
      {Rel::In, {{"in", 0.92}, {"flying in", 0.03}, {"from", 0.05}}},
      {Rel::Riding, {{"riding", 0.6}, {"on", 0.36}, {"sitting on", 0.04}}},
      {Rel::ParkedOn, {{"on", 0.6}, {"parked on", 0.25}, {"in", 0.15}}},
      {Rel::StandingOn, {{"on", 0.5}, {"standing on", 0.25}, {"walking on", 0.1}, {"in", 0.13}, {"walking in", 0.02}}},
      {Rel::AttachedTo, {{"on", 0.5}, {"attached to", 0.3}, {"of", 0.15}, {"mounted on", 0.05}}},
      {Rel::LookingAt, {{"looking at", 0.5}, {"watching", 0.45}, {"near", 0.05}}},
      {Rel::Eating, {{"eating", 0.8}, {"holding", 0.2}}},
      {Rel::HangingOn, {{"on", 0.55}, {"hanging from", 0.2}, {"mounted on", 0.1}, {"attached to", 0.1}, {"painted on", 0.05}}},
      {Rel::PartOf, {{"of", 0.72}, {"on", 0.12}, {"part of", 0.04}, {"belonging to", 0.05}, {"attached to", 0.03}, {"growing on", 0.02}, {"made of", 0.01}, {"for", 0.01}}},
      {Rel::Above, {{"above", 0.8}, {"over", 0.2}}},
  };
  return w;
}

// How readily a VG annotator writes a relation of each kind down (supports, parts and clothing first).
double propensity(Rel r) {
  switch (r) {
    case Rel::OnTopOf: return 3.0;
    case Rel::PartOf: return 2.0;
    case Rel::Wearing: return 6.0;
    case Rel::StandingOn: case Rel::ParkedOn: case Rel::HangingOn: case Rel::AttachedTo: return 1.5;
    case Rel::Holding: return 5.0;
    case Rel::SittingOn: case Rel::Riding: case Rel::Eating: return 2.5;
    case Rel::In: return 6.0;
    case Rel::Above: case Rel::LookingAt: case Rel::SittingAt: return 1.2;
    case Rel::Near: case Rel::NextTo: return 1.1;
    case Rel::InFrontOf: return 0.12;
    default: return 1.0;
  }
}

template <typename W>
size_t weightedPick(const std::vector<W>& items, double (*weight)(const W&), std::mt19937& rng) {
  double total = 0;
  for (const W& w : items) total += weight(w);
  double x = std::uniform_real_distribution<double>(0, total)(rng);
  for (size_t i = 0; i < items.size(); ++i) {
    x -= weight(items[i]);
    if (x < 0) return i;
  }
  return items.size() - 1;
}

}  // namespace

const std::vector<std::string>& vgSggPredicates() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& [name, share] : vgSgg()) out.push_back(name);
    return out;
  }();
  return names;
}

const std::vector<double>& vgSggPredicateShares() {
  static const std::vector<double> shares = [] {
    std::vector<double> out;
    double total = 0;
    for (const auto& [name, share] : vgSgg()) total += share;
    for (const auto& [name, share] : vgSgg()) out.push_back(share / total);
    return out;
  }();
  return shares;
}

const std::vector<std::string>& vgWordingNames(Rel r) {
  static const std::map<Rel, std::vector<std::string>> names = [] {
    std::map<Rel, std::vector<std::string>> out;
    for (const auto& [rel, words] : wordings())
      for (const Word& w : words) out[rel].push_back(w.text);
    return out;
  }();
  static const std::vector<std::string> none;
  auto it = names.find(r);
  return it == names.end() ? none : it->second;
}

void annotateVgLike(std::vector<TrueRelation> seen, const std::vector<int>& worldToScene, std::mt19937& rng, SceneGraph& g) {
  std::uniform_real_distribution<double> u(0, 1);
  const std::vector<std::string>& names = vgSggPredicates();
  auto column = [&](const std::string& word) { return static_cast<int>(std::find(names.begin(), names.end(), word) - names.begin()); };
  // A weighted sample without replacement (each relation's key u^(1/w), the largest keys win).
  std::vector<std::pair<double, size_t>> keys;
  for (size_t i = 0; i < seen.size(); ++i) keys.push_back({std::log(std::max(u(rng), 1e-300)) / propensity(seen[i].rel), i});
  std::sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  const size_t want = std::min(seen.size(), static_cast<size_t>(std::max(1, std::poisson_distribution<int>(5.6)(rng))));
  for (size_t k = 0, added = 0; k < keys.size() && added < want; ++k) {
    const TrueRelation& r = seen[keys[k].second];
    int s = r.s, o = r.o;
    Rel rel = r.rel;
    if (rel == Rel::PartOf && u(rng) < 0.6) {  // "man has head" more often than "head of man"
      std::swap(s, o);
      rel = Rel::Has;
    } else if ((rel == Rel::OnTopOf || rel == Rel::Above) && u(rng) < 0.035) {
      std::swap(s, o);
      rel = Rel::Below;
    } else if (rel == Rel::InFrontOf && u(rng) < 0.55) {
      std::swap(s, o);
      rel = Rel::Behind;
    }
    int p;
    if (rel == Rel::Has) {
      p = column("has");
    } else {
      const auto& ws = wordings().at(rel);
      p = column(ws[weightedPick<Word>(ws, [](const Word& w) { return w.weight; }, rng)].text);
    }
    const double noise = u(rng);
    if (noise < 0.06) {  // a wrong word, drawn as VG's predicates are distributed
      const auto& shares = vgSggPredicateShares();
      p = static_cast<int>(weightedPick<double>(shares, [](const double& w) { return w; }, rng));
    } else if (noise < 0.10) {
      std::swap(s, o);  // written backwards
    }
    if (g.addTriplet({worldToScene[static_cast<size_t>(s)], p, worldToScene[static_cast<size_t>(o)]})) ++added;
  }
}

}  // namespace ogsgg::synth
