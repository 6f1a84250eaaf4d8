// Properties on seeded random scenes: R@K monotone in K (|GT| divisor); "constraints" never lowers
// R@K or mR@K when the GT obeys C; "axioms" leaves no functional, inverse-functional or asymmetric
// conflict among counted triplets.

#include <random>

#include <gtest/gtest.h>

#include "tests/eval/eval_fixture.h"

namespace ogsgg {
namespace {

class MetricProperties : public test::TeresaEval, public ::testing::WithParamInterface<unsigned> {
 protected:
  // A random scene whose GT satisfies C (when `lawful`), with random scores (some NaN).
  std::pair<SceneGraph, ScoreTable> randomScene(std::mt19937& rng, bool lawful) const {
    std::uniform_int_distribution<int> nObj(2, 7), clsPick(0, data.classes.size() - 1), predPick(0, data.predicates.size() - 1);
    const int n = nObj(rng);
    SceneGraph g;
    g.id = std::to_string(rng());
    for (int i = 0; i < n; ++i) g.objects.push_back({clsPick(rng), {}});
    const ConstraintTensor c = ConstraintTensor::build(*onto, binding.classes);
    std::uniform_int_distribution<int> obj(0, n - 1);
    for (int tries = 0; tries < 12; ++tries) {
      const int s = obj(rng), o = obj(rng), p = predPick(rng);
      if (s == o) continue;
      if (lawful && !c.allowed(g.objects[static_cast<size_t>(s)].cls, g.objects[static_cast<size_t>(o)].cls, binding.predicates[static_cast<size_t>(p)]))
        continue;
      g.addTriplet({s, p, o});
    }
    ScoreTable t(n, data.predicates.size());
    std::normal_distribution<float> score(0, 1);
    std::uniform_real_distribution<float> u(0, 1);
    for (float& v : t.data()) v = u(rng) < 0.05f ? std::nanf("") : score(rng);
    // GT gets a boost, so recall is not all noise.
    for (const Triplet& x : g.triplets) t.at(ScoreTable::rowOf(x.s, x.o, n), x.p) += 1.0f;
    return {g, t};
  }
  MetricValues evalOne(const SceneGraph& g, const ScoreTable& t, PostLevel level, int k, int K, RecallDivisor d) const {
    PostProcessor post(*onto, postBinding(), level);
    PostResult r;
    post.run(g, t, k, K, r);
    MetricsAccumulator acc(data.predicates.size(), {K}, k, d);
    acc.add(static_cast<int>(g.objects.size()), g.triplets, {}, r);
    return acc.values(K);
  }
};

TEST_P(MetricProperties, RecallNeverDecreasesWithKForTheGtDivisor) {
  std::mt19937 rng(GetParam());
  for (int i = 0; i < 100; ++i) {
    const auto [g, t] = randomScene(rng, false);
    for (int k : {1, 8})
      for (PostLevel level : {PostLevel::None, PostLevel::Axioms}) {
        double last = -1;
        for (int K = 1; K <= 30; ++K) {
          const double r = evalOne(g, t, level, k, K, RecallDivisor::Gt).recall;
          EXPECT_GE(r + 1e-12, last) << "K=" << K << " k=" << k;
          EXPECT_LE(r, 1.0 + 1e-12);
          last = r;
        }
      }
  }
}

TEST_P(MetricProperties, ConstraintsNeverLowerRecallWhenGtObeysC) {
  std::mt19937 rng(GetParam() * 7919u);
  for (int i = 0; i < 150; ++i) {
    const auto [g, t] = randomScene(rng, true);
    for (int k : {1, 2, 8})
      for (int K : {1, 3, 10, 50})
        for (RecallDivisor d : {RecallDivisor::MinKGt, RecallDivisor::Gt}) {
          const MetricValues none = evalOne(g, t, PostLevel::None, k, K, d);
          const MetricValues cons = evalOne(g, t, PostLevel::Constraints, k, K, d);
          EXPECT_GE(cons.recall + 1e-12, none.recall) << "image " << i << " k=" << k << " K=" << K;
          EXPECT_GE(cons.meanRecall + 1e-12, none.meanRecall);
        }
  }
}

TEST_P(MetricProperties, AxiomsLeaveNoCharacteristicConflict) {
  std::mt19937 rng(GetParam() + 17);
  PostProcessor post(*onto, postBinding(), PostLevel::Axioms);
  for (int i = 0; i < 200; ++i) {
    const auto [g, t] = randomScene(rng, false);
    PostResult r;
    post.run(g, t, 8, 0, r);
    std::set<std::tuple<int, int, int>> accepted;
    std::set<std::pair<int, int>> subj, obj;  // (object, column)
    for (const RankedTriplet& x : r.ranked) accepted.insert({x.s, x.p, x.o});
    for (const RankedTriplet& x : r.ranked) {
      const ObjectProperty& p = onto->property(binding.predicates[static_cast<size_t>(x.p)]);
      if (p.has(Characteristic::Functional)) EXPECT_TRUE(subj.insert({x.s, x.p}).second) << p.label << " twice for subject " << x.s;
      if (p.has(Characteristic::InverseFunctional)) EXPECT_TRUE(obj.insert({x.o, x.p}).second) << p.label << " twice for object " << x.o;
      if (p.has(Characteristic::Asymmetric)) EXPECT_FALSE(accepted.count({x.o, x.p, x.s}));
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, MetricProperties, ::testing::Values(1u, 2u, 3u));

}  // namespace
}  // namespace ogsgg
