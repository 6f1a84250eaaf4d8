#pragma once
// A scene graph laid out by Graphviz (libgvc, "dot", left to right) — the one renderer of the product:
// the studio draws its geometry, and its DOT and SVG text are what the studio, `ogsgg inspect` and the
// experiment report export. Object nodes coloured like their boxes, predicate-labelled edges by kind.

#include <string>
#include <vector>

#include "core/inspect/palette.h"

namespace ogsgg {

/** What to draw. Node ids are object indices; edges refer to them. */
struct SceneGraphDrawing {
  struct Node {
    int id = 0;
    std::string label;
    Rgb color;
  };
  struct Edge {
    int from = 0, to = 0;
    std::string label;
    EdgeKind kind = EdgeKind::Unmatched;
  };
  std::vector<Node> nodes;
  std::vector<Edge> edges;
};

struct Point {
  double x = 0, y = 0;
};

/** Positions in points, y down, origin at the drawing's top left. */
struct SceneGraphLayout {
  struct Node {
    int id = 0;
    double x = 0, y = 0, width = 0, height = 0;  // the box: top left and size
    std::string label;
    Rgb color;
  };
  struct Edge {
    std::vector<Point> spline;  // a start point, then three points per cubic segment
    Point labelAt, headFrom, headTo;  // headFrom → headTo: the arrow head
    std::string label;
    EdgeKind kind = EdgeKind::Unmatched;
    int from = 0, to = 0;
  };
  double width = 0, height = 0;
  std::vector<Node> nodes;
  std::vector<Edge> edges;
  std::string dot, svg;
};

/** Lays the drawing out. Thread-safe (Graphviz is not: calls are serialised on one process-wide context). */
SceneGraphLayout layoutSceneGraph(const SceneGraphDrawing& drawing);

}  // namespace ogsgg
