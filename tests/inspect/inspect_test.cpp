// core/inspect: the scene graph renderer (many layouts in one process, threads included; colours in
// one place), the one-image comparison against the evaluator's own numbers, and score alignment.

#include <cmath>
#include <thread>

#include <gtest/gtest.h>

#include "core/eval/evaluation.h"
#include "core/inspect/image_comparison.h"
#include "core/inspect/scene_graph_layout.h"
#include "core/ontology/scene_binding.h"
#include "core/scene/formats/dataset_format.h"
#include "core/scores/score_table.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

SceneGraphDrawing triangle() {
  SceneGraphDrawing d;
  for (int i = 0; i < 3; ++i) d.nodes.push_back({i, "object " + std::to_string(i), objectColor(i)});
  d.edges = {{0, 1, "on", EdgeKind::Matched}, {1, 2, "near", EdgeKind::Unmatched}, {2, 0, "has", EdgeKind::Implied}, {0, 2, "in", EdgeKind::Pruned}};
  return d;
}

// Issue 28: a class or predicate name with a backslash is drawn as written, not read as a Graphviz escape
// (\N was replaced by the node's id, \n broke the line).
TEST(SceneGraphLayout, BackslashesInNamesAreShownAsWritten) {
  SceneGraphDrawing d;
  d.nodes = {{0, "a\\Nb", objectColor(0)}, {1, "c\\nd", objectColor(1)}};
  d.edges = {{0, 1, "on\\G", EdgeKind::Matched}};
  const SceneGraphLayout l = layoutSceneGraph(d);
  EXPECT_NE(l.svg.find(">a\\Nb<"), std::string::npos) << l.svg;
  EXPECT_NE(l.svg.find(">c\\nd<"), std::string::npos);
  EXPECT_NE(l.svg.find(">on\\G<"), std::string::npos);
}

TEST(SceneGraphLayout, LaysOutNodesAndEdgesWithTheirColours) {
  const SceneGraphLayout l = layoutSceneGraph(triangle());
  ASSERT_EQ(l.nodes.size(), 3u);
  ASSERT_EQ(l.edges.size(), 4u);
  EXPECT_GT(l.width, 0);
  EXPECT_GT(l.height, 0);
  for (const auto& n : l.nodes) {
    EXPECT_GE(n.x, -0.5);
    EXPECT_LE(n.x + n.width, l.width + 0.5);
    EXPECT_GE(n.y, -0.5);
    EXPECT_LE(n.y + n.height, l.height + 0.5);
  }
  for (const auto& e : l.edges) {
    EXPECT_GE(e.spline.size(), 4u) << e.label;
    EXPECT_EQ((e.spline.size() - 1) % 3, 0u) << e.label;
  }
  for (EdgeKind k : {EdgeKind::Matched, EdgeKind::Unmatched, EdgeKind::Implied, EdgeKind::Pruned}) {
    EXPECT_NE(l.dot.find(edgeColor(k).hex()), std::string::npos) << edgeColor(k).hex();
    EXPECT_NE(l.svg.find(edgeColor(k).hex()), std::string::npos) << edgeColor(k).hex();
  }
  EXPECT_NE(l.svg.find("✗ in"), std::string::npos);
  EXPECT_NE(l.dot.find(objectColor(1).hex()), std::string::npos);
  EXPECT_EQ(objectColor(1).hex(), "#ff7f0e");
}

// Graphviz 2.42 read freed memory on the second layout when each layout had a context of its own
// (AddressSanitizer reported it in the predict view); the renderer must hold up to many, from threads.
TEST(SceneGraphLayout, ManyLayoutsFromSeveralThreadsAgree) {
  const std::string svg = layoutSceneGraph(triangle()).svg;
  std::vector<std::thread> threads;
  std::vector<int> same(4, 0);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int i = 0; i < 5; ++i) same[static_cast<size_t>(t)] += layoutSceneGraph(triangle()).svg == svg;
    });
  for (auto& th : threads) th.join();
  for (int s : same) EXPECT_EQ(s, 5);
}

TEST(SceneGraphLayout, EdgesToMissingNodesAreLeftOut) {
  SceneGraphDrawing d = triangle();
  d.edges.push_back({0, 9, "ghost", EdgeKind::Matched});
  const SceneGraphLayout l = layoutSceneGraph(d);
  EXPECT_EQ(l.edges.size(), 4u);
  EXPECT_EQ(l.svg.find("ghost"), std::string::npos);
}

TEST(ImageComparison, MatchesTheEvaluatorOnOneImage) {
  auto onto = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  auto ds = readDataset(test::repoPath("sample_data/teresa-like/teresa-like.json"));
  ASSERT_TRUE(onto && ds) << (onto ? ds.error().what() : onto.error().what());
  const SceneGraph& g = ds->images.at(0);
  const int n = static_cast<int>(g.objects.size()), P = ds->predicates.size();
  ScoreTable t(n, P, 0.0f);
  for (int r = 0; r < t.rows(); ++r)
    for (int p = 0; p < P; ++p) t.at(r, p) = static_cast<float>(std::sin(r * 7.0 + p * 3.0));
  const ImageComparison c = compareImage(*onto, *ds, g, t, 20, 1, PostLevel::Constraints);
  EXPECT_FALSE(c.pruned.empty());  // random scores break domain/range somewhere
  for (const PrunedTriplet& p : c.pruned) {
    const std::string line = prunedLine(*ds, g, p);
    EXPECT_NE(line.find(ds->predicates.name(p.p)), std::string::npos) << line;
    EXPECT_NE(line.find(p.axiom), std::string::npos) << line;
  }
  // The same numbers as the dataset evaluator for a one-image dataset.
  Dataset one = *ds;
  one.images = {g};
  ScoreSet set;
  set.images[g.id] = t;
  EvaluationOptions o;
  o.Ks = {20};
  o.ks = {1, P};
  o.levels = {PostLevel::None, PostLevel::Constraints};
  EvaluationReport report;
  const SceneBinding binding = SceneBinding::bind(*onto, one.classes, one.predicates);
  auto status = evaluate(one, set, *onto, binding, nullptr, o, "one image", report);
  ASSERT_TRUE(status) << status.error().what();
  const auto recall = [&](PostLevel level, int k) {
    for (const EvaluationRow& row : report.rows)
      if (row.level == level) return 100.0 * row.values.at(k).at(20).recall;
    return -1.0;
  };
  EXPECT_NEAR(c.baselineMetrics.recallK1, recall(PostLevel::None, 1), 1e-9);
  EXPECT_NEAR(c.ogsggMetrics.recallK1, recall(PostLevel::Constraints, 1), 1e-9);
  EXPECT_NEAR(c.ogsggMetrics.recallKP, recall(PostLevel::Constraints, P), 1e-9);
  // Matched flags say what the annotation holds.
  for (const GraphTriplet& gt : c.ogsgg) EXPECT_EQ(gt.matched, g.hasTriplet({gt.triplet.s, gt.triplet.p, gt.triplet.o}));
}

TEST(ScoreAlignment, NamedColumnsTakeTheWantedOrder) {
  ScoreSet s;
  s.predicates = {"near", "on", "Sitting On"};
  ScoreTable t(2, 3, 0.0f);
  for (int r = 0; r < 2; ++r)
    for (int p = 0; p < 3; ++p) t.at(r, p) = static_cast<float>(10 * r + p);
  s.images["a"] = t;
  ASSERT_TRUE(alignScores(s, {"sitting on", "near"}, "s.json"));
  EXPECT_EQ(s.predicates, (std::vector<std::string>{"sitting on", "near"}));
  EXPECT_EQ(s.images["a"].at(1, 0), 12.0f);
  EXPECT_EQ(s.images["a"].at(1, 1), 10.0f);
}

TEST(ScoreAlignment, AMissingColumnIsAnErrorOrNaN) {
  ScoreSet s;
  s.predicates = {"on"};
  s.images["a"] = ScoreTable(2, 1, 1.0f);
  ScoreSet lenient = s;
  auto strict = alignScores(s, {"on", "holding"}, "s.json");
  ASSERT_FALSE(strict);
  EXPECT_NE(std::string(strict.error().what()).find("s.json"), std::string::npos);
  EXPECT_NE(std::string(strict.error().what()).find("no column for the predicate \"holding\""), std::string::npos);
  ASSERT_TRUE(alignScores(lenient, {"on", "holding"}, "s.json", MissingColumn::NaN));
  EXPECT_EQ(lenient.images["a"].at(0, 0), 1.0f);
  EXPECT_TRUE(std::isnan(lenient.images["a"].at(0, 1)));
}

TEST(ScoreAlignment, ATableWiderOrNarrowerThanItsNamesIsAnError) {
  ScoreSet s;
  s.predicates = {"on", "near"};
  s.images["img 7"] = ScoreTable(2, 3, 1.0f);
  auto r = alignScores(s, {"near", "on"}, "s.zip");
  ASSERT_FALSE(r);
  EXPECT_NE(std::string(r.error().what()).find("image img 7: 3 score columns, but 2 predicates are named"), std::string::npos) << r.error().what();
  EXPECT_FALSE(alignScores(ScoreTable(2, 1, 0.0f), {"on", "near"}, {"near"}));
}

}  // namespace
}  // namespace ogsgg
