// Issue 30, "Done when": `ogsgg evaluate --predictions` on a Scene-Graph-Benchmark custom_prediction.json of the whole
// sample set (sample_data/teresa-like, 25 images), written here from the sample's boxes, with known scores, and
// checked against values the test derives from how it built the file.
//
// Per image, the file holds:
//  - boxes: each annotated box moved by 5 % of its width and 4 % of its height and made 6 % wider (IoU with its own
//    box about 0.85; the test checks that no other annotated box of the class reaches 0.5); in every fourth image the
//    subject of the first triplet is found as a box 40 % of its sides (IoU 0.16: its triplets cannot match). Labels
//    are the annotated classes, box scores 0.9.
//  - the annotated triplets: the j-th scored 0.80 - 0.0005 j (a pair's row holds all of its predicates; under the
//    graph constraint k = 1 only the best of a row is ranked);
//  - refused decoys: up to 3 pairs that no triplet links either way, whose subject is not a person, scored for
//    `holding` at 0.99 - 0.0001 d, above every annotated triplet: C refuses them (the domain of holding is person);
//  - functional decoys: after an annotated triplet of a functional predicate, the same subject and predicate to
//    another object of the object's class, 0.0001 below it: C allows it (the same cell), the axioms level culls it.
// The expected values come from a walk of that list written here from the rules (detection_recall.h,
// post_processor.h): `none` ranks it as it is; `constraints` drops the refused decoys; `axioms` drops them too, then
// walks best first, culls a functional predicate whose subject has one and an inverse-functional one whose object has
// one, and matches an accepted triplet's inverse / symmetric triplet at its place without taking one (implied
// `free`); a triplet already accepted that way takes no place of its own.

#include <cmath>
#include <map>
#include <set>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/eval/detection_recall.h"
#include "core/ontology/constraint_tensor.h"
#include "core/ontology/scene_binding.h"
#include "core/scene/formats/ogsgg_json.h"
#include "core/scores/score_table.h"
#include "core/util/atomic_file.h"
#include "core/util/text.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

struct Entry {
  int s, p, o;
  double score;
  bool refused;  // a refused decoy (outside C)
};

struct ImagePlan {
  const SceneGraph* gt;
  std::vector<Box> boxes;
  int lost = -1;               // the object found too small, or -1
  std::vector<Entry> entries;  // every positive score of the file
};

// What the ontology says of each test predicate, for the walk.
struct PredicateFacts {
  bool functional = false, inverseFunctional = false, asymmetric = false;
  int implied = -1;  // the column of its inverse (itself when symmetric), or -1
};

// Counted place (1-based) at which each annotated triplet of the plan is matched, 0 = never, at one level.
std::vector<int> placesAt(const ImagePlan& plan, PostLevel level, const std::vector<PredicateFacts>& facts) {
  // Graph constraint k = 1: the best entry of each row.
  std::map<std::pair<int, int>, Entry> best;
  for (const Entry& e : plan.entries) {
    auto [it, fresh] = best.emplace(std::make_pair(e.s, e.o), e);
    if (!fresh && e.score > it->second.score) it->second = e;
  }
  std::vector<Entry> ranked;
  for (const auto& [row, e] : best)
    if (level == PostLevel::None || !e.refused) ranked.push_back(e);
  std::sort(ranked.begin(), ranked.end(), [](const Entry& a, const Entry& b) { return a.score > b.score; });
  std::map<std::tuple<int, int, int>, int> accepted;  // (s, p, o) -> place
  std::set<std::pair<int, int>> subjectHas, objectHas;  // (object, p)
  int counted = 0;
  for (const Entry& e : ranked) {
    if (level != PostLevel::Axioms) {
      accepted.emplace(std::make_tuple(e.s, e.p, e.o), ++counted);
      continue;
    }
    if (accepted.count({e.s, e.p, e.o})) continue;
    const PredicateFacts& f = facts[static_cast<size_t>(e.p)];
    if ((f.functional && subjectHas.count({e.s, e.p})) || (f.inverseFunctional && objectHas.count({e.o, e.p})) ||
        (f.asymmetric && accepted.count({e.o, e.p, e.s})))
      continue;
    const int place = ++counted;
    auto take = [&](int s, int p, int o) {
      accepted.emplace(std::make_tuple(s, p, o), place);
      subjectHas.insert({s, p});
      objectHas.insert({o, p});
    };
    take(e.s, e.p, e.o);
    if (f.implied >= 0 && !accepted.count({e.o, f.implied, e.s})) take(e.o, f.implied, e.s);
  }
  std::vector<int> places;
  for (const Triplet& t : plan.gt->triplets) {
    auto it = accepted.find({t.s, t.p, t.o});
    places.push_back(it == accepted.end() || t.s == plan.lost || t.o == plan.lost ? 0 : it->second);
  }
  return places;
}

TEST(SgdetSampleSet, PredictionsOfTheWholeSampleGiveTheValuesOfTheirConstruction) {
  const std::string dir = test::scratchDir("sgdet-sample");
  const std::string testSet = test::repoPath("sample_data/teresa-like/teresa-like.json");
  auto ds = readOgsggJson(testSet, defaultNamesPath(testSet));
  ASSERT_TRUE(ds) << ds.error().what();
  ASSERT_EQ(ds->images.size(), 25u);
  auto onto = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  ASSERT_TRUE(onto) << onto.error().what();
  ASSERT_TRUE(onto->restrictionRules().empty());  // no ≤ 1 rule for the walk to know
  const SceneBinding binding = SceneBinding::bind(*onto, ds->classes, ds->predicates);
  ASSERT_TRUE(binding.problems.empty());
  const int P = ds->predicates.size();
  std::vector<PredicateFacts> facts(static_cast<size_t>(P));
  for (int p = 0; p < P; ++p) {
    const ObjectProperty& prop = onto->property(binding.predicates[static_cast<size_t>(p)]);
    PredicateFacts& f = facts[static_cast<size_t>(p)];
    f.functional = prop.has(Characteristic::Functional);
    f.inverseFunctional = prop.has(Characteristic::InverseFunctional);
    f.asymmetric = prop.has(Characteristic::Asymmetric);
    if (prop.has(Characteristic::Symmetric)) f.implied = p;
    for (int inv : prop.inverses)
      if (binding.predicateOf[static_cast<size_t>(inv)] >= 0) f.implied = binding.predicateOf[static_cast<size_t>(inv)];
  }
  std::vector<int> tensorClasses;
  for (int c = 0; c < ds->classes.size(); ++c) tensorClasses.push_back(binding.classes[static_cast<size_t>(c)]);
  const ConstraintTensor C = ConstraintTensor::build(*onto, tensorClasses);
  const auto allowed = [&](int s, int o, int p) { return C.allowed(s, o, binding.predicates[static_cast<size_t>(p)]); };  // dataset ids
  const int holding = *ds->predicates.find("holding"), person = *ds->classes.find("person");

  std::vector<ImagePlan> plans;
  size_t refusedDecoys = 0, functionalDecoys = 0, lostImages = 0;
  for (size_t i = 0; i < ds->images.size(); ++i) {
    const SceneGraph& g = ds->images[i];
    ImagePlan plan{&g, {}, -1, {}};
    const int n = static_cast<int>(g.objects.size());
    if (i % 4 == 3 && !g.triplets.empty()) plan.lost = g.triplets.front().s;
    for (int k = 0; k < n; ++k) {
      const Box& b = g.objects[static_cast<size_t>(k)].box;
      plan.boxes.push_back(k == plan.lost ? Box{b.x, b.y, 0.4 * b.w, 0.4 * b.h} : Box{b.x + 0.05 * b.w, b.y + 0.04 * b.h, 1.06 * b.w, b.h});
      // Each found box overlaps its own annotated box (IoU >= 0.5, the lost one not) and no other of its class.
      for (int m = 0; m < n; ++m) {
        if (g.objects[static_cast<size_t>(m)].cls != g.objects[static_cast<size_t>(k)].cls) continue;
        const bool overlaps = intersectionOverUnion(plan.boxes.back(), g.objects[static_cast<size_t>(m)].box) >= 0.5;
        ASSERT_EQ(overlaps, m == k && k != plan.lost) << "image " << g.id << " objects " << k << ", " << m;
      }
    }
    lostImages += plan.lost >= 0;
    std::set<std::pair<int, int>> linked, used;
    for (const Triplet& t : g.triplets) {
      linked.insert({t.s, t.o});
      linked.insert({t.o, t.s});
    }
    for (size_t j = 0; j < g.triplets.size(); ++j) {
      const Triplet& t = g.triplets[j];
      const double score = 0.80 - 0.0005 * static_cast<double>(j);
      ASSERT_TRUE(allowed(g.objects[static_cast<size_t>(t.s)].cls, g.objects[static_cast<size_t>(t.o)].cls, t.p));
      plan.entries.push_back({t.s, t.p, t.o, score, false});
      used.insert({t.s, t.o});
    }
    for (size_t j = 0; j < g.triplets.size(); ++j) {
      const Triplet& t = g.triplets[j];
      if (!facts[static_cast<size_t>(t.p)].functional) continue;
      for (int o2 = 0; o2 < n; ++o2) {
        if (o2 == t.o || o2 == t.s || g.objects[static_cast<size_t>(o2)].cls != g.objects[static_cast<size_t>(t.o)].cls) continue;
        if (linked.count({t.s, o2}) || used.count({t.s, o2})) continue;
        ASSERT_TRUE(allowed(g.objects[static_cast<size_t>(t.s)].cls, g.objects[static_cast<size_t>(o2)].cls, t.p));
        plan.entries.push_back({t.s, t.p, o2, 0.80 - 0.0005 * static_cast<double>(j) - 0.0001, false});
        used.insert({t.s, o2});
        ++functionalDecoys;
        break;
      }
    }
    int decoys = 0;
    for (int a = 0; a < n && decoys < 3; ++a)
      for (int b = 0; b < n && decoys < 3; ++b) {
        const int ca = g.objects[static_cast<size_t>(a)].cls, cb = g.objects[static_cast<size_t>(b)].cls;
        if (a == b || ca == person || linked.count({a, b}) || used.count({a, b}) || used.count({b, a})) continue;
        ASSERT_FALSE(allowed(ca, cb, holding));
        plan.entries.push_back({a, holding, b, 0.99 - 0.0001 * decoys, true});
        used.insert({a, b});
        ++decoys;
        ++refusedDecoys;
      }
    plans.push_back(std::move(plan));
  }
  // The construction has something for each level to do.
  EXPECT_GT(refusedDecoys, 50u);
  EXPECT_GT(functionalDecoys, 20u);
  EXPECT_EQ(lostImages, 6u);

  // The files, as Scene-Graph-Benchmark's custom inference writes them.
  nlohmann::json info{{"idx_to_files", nlohmann::json::array()}, {"ind_to_classes", {"__background__"}}, {"ind_to_predicates", {"__background__"}}};
  for (int c = 0; c < ds->classes.size(); ++c) info["ind_to_classes"].push_back(ds->classes.name(c));
  for (int p = 0; p < P; ++p) info["ind_to_predicates"].push_back(ds->predicates.name(p));
  nlohmann::json predictions = nlohmann::json::object();
  for (size_t i = 0; i < plans.size(); ++i) {
    const ImagePlan& plan = plans[i];
    info["idx_to_files"].push_back("datasets/teresa-like/" + plan.gt->id + ".png");
    nlohmann::json img{{"bbox", nlohmann::json::array()}, {"bbox_labels", nlohmann::json::array()}, {"bbox_scores", nlohmann::json::array()},
                       {"rel_pairs", nlohmann::json::array()}, {"rel_labels", nlohmann::json::array()}, {"rel_scores", nlohmann::json::array()},
                       {"rel_all_scores", nlohmann::json::array()}};
    for (size_t k = 0; k < plan.boxes.size(); ++k) {
      const Box& b = plan.boxes[k];
      img["bbox"].push_back({b.x, b.y, b.x + b.w, b.y + b.h});
      img["bbox_labels"].push_back(plan.gt->objects[k].cls + 1);
      img["bbox_scores"].push_back(0.9);
    }
    std::map<std::pair<int, int>, std::vector<double>> rows;
    for (const Entry& e : plan.entries) {
      auto& row = rows.try_emplace({e.s, e.o}, static_cast<size_t>(P) + 1, 0.0).first->second;
      row[static_cast<size_t>(e.p) + 1] = e.score;
    }
    for (auto& [pair, row] : rows) {
      const auto top = std::max_element(row.begin() + 1, row.end());
      row[0] = 1.0 - *top;
      img["rel_pairs"].push_back({pair.first, pair.second});
      img["rel_labels"].push_back(top - row.begin());
      img["rel_scores"].push_back(*top);
      img["rel_all_scores"].push_back(row);
    }
    predictions[std::to_string(i)] = img;
  }
  ASSERT_TRUE(writeFileAtomic(dir + "/custom_prediction.json", predictions.dump()));
  ASSERT_TRUE(writeFileAtomic(dir + "/custom_data_info.json", info.dump()));

  const std::vector<int> Ks{5, 10, 20, 50};
  const test::CliRun r = test::ogsgg("evaluate --ontology " + test::repoPath("ontologies/teresa.owl") + " --test " + testSet + " --predictions " +
                                     dir + "/custom_prediction.json --k 1 --K 5,10,20,50 -o " + dir + "/sgdet.json");
  ASSERT_EQ(r.code, 0) << r.out;
  std::string text;
  ASSERT_TRUE(readFile(dir + "/sgdet.json", text));
  const nlohmann::json report = nlohmann::json::parse(text);
  ASSERT_EQ(report["sgdet"]["images"].get<int>(), 25) << text;
  ASSERT_EQ(report["sgdet"]["rows"].size(), 3u) << text;
  std::map<std::string, std::vector<double>> measuredR;
  for (const auto& row : report["sgdet"]["rows"]) {
    const std::string name = row["post"].get<std::string>();
    auto level = parsePostLevel(name);
    ASSERT_TRUE(level) << name;
    // Expected: R@K the mean over images of matched / annotated; mR@K per predicate over the images that have it, / P.
    std::vector<double> recall(Ks.size(), 0.0), meanRecall(Ks.size(), 0.0);
    std::vector<std::vector<double>> perPredicate(Ks.size(), std::vector<double>(static_cast<size_t>(P), 0.0));
    std::vector<int> imagesWith(static_cast<size_t>(P), 0);
    for (const ImagePlan& plan : plans) {
      const std::vector<int> places = placesAt(plan, *level, facts);
      std::vector<int> count(static_cast<size_t>(P), 0);
      for (const Triplet& t : plan.gt->triplets) ++count[static_cast<size_t>(t.p)];
      for (int p = 0; p < P; ++p) imagesWith[static_cast<size_t>(p)] += count[static_cast<size_t>(p)] > 0;
      for (size_t k = 0; k < Ks.size(); ++k) {
        std::vector<int> matched(static_cast<size_t>(P), 0);
        int all = 0;
        for (size_t j = 0; j < places.size(); ++j)
          if (places[j] && places[j] <= Ks[k]) {
            ++all;
            ++matched[static_cast<size_t>(plan.gt->triplets[j].p)];
          }
        recall[k] += static_cast<double>(all) / static_cast<double>(places.size()) / static_cast<double>(plans.size());
        for (int p = 0; p < P; ++p)
          if (count[static_cast<size_t>(p)]) perPredicate[k][static_cast<size_t>(p)] += static_cast<double>(matched[static_cast<size_t>(p)]) / count[static_cast<size_t>(p)];
      }
    }
    for (size_t k = 0; k < Ks.size(); ++k) {
      for (int p = 0; p < P; ++p)
        if (imagesWith[static_cast<size_t>(p)]) meanRecall[k] += perPredicate[k][static_cast<size_t>(p)] / imagesWith[static_cast<size_t>(p)] / P;
      const auto& m = row["metrics"][k];
      ASSERT_EQ(m["K"].get<int>(), Ks[k]);
      EXPECT_NEAR(m["R"].get<double>(), recall[k], 1e-9) << name << " K=" << Ks[k];
      EXPECT_NEAR(m["mR"].get<double>(), meanRecall[k], 1e-9) << name << " K=" << Ks[k];
      measuredR[name].push_back(m["R"].get<double>());
    }
  }
  // What the levels do to this file: the refused decoys hold the first places at `none`; the axioms level frees the
  // places of the functional decoys and adds the implied triplets.
  for (size_t k = 0; k < Ks.size(); ++k) {
    EXPECT_LE(measuredR["none"][k], measuredR["constraints"][k]) << Ks[k];
    EXPECT_LE(measuredR["constraints"][k], measuredR["axioms"][k]) << Ks[k];
  }
  EXPECT_LT(measuredR["none"][0], measuredR["constraints"][0]);
  EXPECT_LT(measuredR["constraints"][1], measuredR["axioms"][1]);
  // The lost boxes: their triplets are never matched, so even K = 50 at the axioms level stays below 1.
  EXPECT_LT(measuredR["axioms"][3], 1.0);
}

}  // namespace
}  // namespace ogsgg
