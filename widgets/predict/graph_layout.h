#pragma once
// A scene graph laid out by Graphviz (libgvc, "dot", left to right): object nodes, predicate-labelled
// edges. The result holds what a Qt view draws (positions in points, y down), and the same graph as
// DOT and SVG text for export.

#include <QColor>
#include <QPainterPath>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <vector>

#include "widgets/predict/prediction.h"

namespace ogsgg {

struct GraphInput {
  struct Node {
    int id = 0;
    QString label;
    QColor color;
  };
  struct Edge {
    int from = 0, to = 0;
    QString label;
    enum class Kind { Matched, Unmatched, Implied, Pruned } kind = Kind::Unmatched;  // Pruned: removed by OG-SGG (baseline graph)
  };
  std::vector<Node> nodes;
  std::vector<Edge> edges;
};

struct GraphLayout {
  struct Node {
    int id = 0;
    QRectF rect;
    QString label;
    QColor color;
  };
  struct Edge {
    QPainterPath path;
    QPointF labelAt, headFrom, headTo;  // the arrow head's direction
    QString label;
    GraphInput::Edge::Kind kind;
    int from = 0, to = 0;
  };
  QRectF bounds;
  std::vector<Node> nodes;
  std::vector<Edge> edges;
  QString dot, svg;
};

GraphLayout layoutGraph(const GraphInput& input);

/** The graph of ranked triplets: objects as nodes coloured like their boxes, edges by kind; `pruned` (the
 *  triplets OG-SGG removed) are drawn as such, in the baseline graph. */
GraphInput graphInputOf(const Dataset& dataset, const SceneGraph& image, const std::vector<GraphTriplet>& triplets,
                        const std::vector<PrunedTriplet>* pruned = nullptr);

}  // namespace ogsgg
