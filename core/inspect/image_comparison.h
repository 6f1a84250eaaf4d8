#pragma once
// What inspection shows for one image, in one place for the studio and `ogsgg inspect`: the baseline
// (no pruning) and the OG-SGG ranking at a post level, each triplet marked matched / not matched against
// the annotation, the pruned triplets with the axiom and the triplet they conflict with, R@K / mR@K of
// both for this image (as `ogsgg evaluate` computes them), captions, and the exports built from them.

#include <string>
#include <vector>

#include "core/eval/post_processor.h"
#include "core/inspect/scene_graph_layout.h"
#include "core/ontology/ontology.h"
#include "core/scene/dataset.h"
#include "core/scores/score_table.h"

namespace ogsgg {

struct GraphTriplet {
  RankedTriplet triplet;  // p: the dataset predicate
  bool matched = false;   // in the annotation
};

struct ImageMetrics {
  double recallK1 = 0, recallKP = 0, meanRecallK1 = 0, meanRecallKP = 0;  // in %, at the chosen K
};

struct ImageComparison {
  std::vector<GraphTriplet> baseline, ogsgg;
  std::vector<PrunedTriplet> pruned;
  ImageMetrics baselineMetrics, ogsggMetrics;
};

/** Baseline vs OG-SGG for one image: top-K under graph constraint k; metrics at k = 1 and k = P. */
ImageComparison compareImage(const Ontology& ontology, const Dataset& dataset, const SceneGraph& image, const ScoreTable& scores, int K, int k,
                             PostLevel level, Semantics semantics = Semantics::Restrictions);

/** One sentence per person of the graph ("Person 1 is sitting on chair 2. Person 1 is holding cup 1."). */
std::string captions(const Dataset& dataset, const SceneGraph& image, const std::vector<GraphTriplet>& graph);

/** The image as RDF Turtle individuals of the ontology: each object typed by its class, each triplet a property assertion. */
std::string sceneTurtle(const Ontology& ontology, const Dataset& dataset, const SceneGraph& image, const std::vector<GraphTriplet>& graph);

/** "person 1 sitting on cup 1 (0.93): domain of sitting on is …; conflicts with …": one pruned triplet, as the studio lists it. */
std::string prunedLine(const Dataset& dataset, const SceneGraph& image, const PrunedTriplet& pruned);

/** The image's metrics as a Markdown table (rows R@K / mR@K at k = 1 and k = P; baseline, OG-SGG, Δ), as the studio's table. */
std::string metricsMarkdown(const ImageComparison& comparison, int K);
/** The pruned triplets as a Markdown list of prunedLine()s. */
std::string prunedMarkdown(const Dataset& dataset, const SceneGraph& image, const ImageComparison& comparison, PostLevel level);

/** The drawing of ranked triplets: objects as nodes coloured like their boxes, edges by kind; `pruned`
 *  (the triplets OG-SGG removed) drawn as such, in the baseline graph. */
SceneGraphDrawing drawingOf(const Dataset& dataset, const SceneGraph& image, const std::vector<GraphTriplet>& triplets,
                            const std::vector<PrunedTriplet>* pruned = nullptr);

/** The comparison's two pictures, laid out: the baseline graph with OG-SGG's pruned triplets marked, and OG-SGG's
 *  graph. The studio's predict view, `ogsgg inspect` and the experiment's qualitative page draw these. */
struct ComparisonLayouts {
  SceneGraphLayout baseline, ogsgg;
};
ComparisonLayouts layoutComparison(const Dataset& dataset, const SceneGraph& image, const ImageComparison& comparison);

}  // namespace ogsgg
