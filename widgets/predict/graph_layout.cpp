#include "widgets/predict/graph_layout.h"

#include <map>
#include <set>
#include <tuple>

#include <graphviz/gvc.h>

#include "widgets/annotate/annotation_canvas.h"

namespace ogsgg {
namespace {

void set(void* object, const char* name, const QString& value) {
  agsafeset(object, const_cast<char*>(name), value.toUtf8().data(), const_cast<char*>(""));
}

QString render(GVC_t* gvc, Agraph_t* g, const char* format) {
  char* data = nullptr;
  unsigned int length = 0;
  if (gvRenderData(gvc, g, format, &data, &length) != 0 || !data) return {};
  const QString text = QString::fromUtf8(data, static_cast<qsizetype>(length));
  gvFreeRenderData(data);
  return text;
}

QString edgeColor(GraphInput::Edge::Kind k) {
  switch (k) {
    case GraphInput::Edge::Kind::Matched: return QStringLiteral("#2c9a2c");
    case GraphInput::Edge::Kind::Implied: return QStringLiteral("#7a7a7a");
    case GraphInput::Edge::Kind::Pruned: return QStringLiteral("#e67e22");
    case GraphInput::Edge::Kind::Unmatched: break;
  }
  return QStringLiteral("#c0392b");
}

}  // namespace

GraphLayout layoutGraph(const GraphInput& input) {
  GraphLayout out;
  GVC_t* gvc = gvContext();
  Agraph_t* g = agopen(const_cast<char*>("scene"), Agdirected, nullptr);
  set(g, "rankdir", QStringLiteral("LR"));
  set(g, "nodesep", QStringLiteral("0.35"));
  set(g, "ranksep", QStringLiteral("0.9"));
  set(g, "fontname", QStringLiteral("DejaVu Sans"));
  std::map<int, Agnode_t*> nodes;
  for (const auto& n : input.nodes) {
    Agnode_t* v = agnode(g, QString::number(n.id).toUtf8().data(), 1);
    set(v, "label", n.label);
    set(v, "shape", QStringLiteral("box"));
    set(v, "style", QStringLiteral("rounded,filled"));
    set(v, "fillcolor", n.color.name());
    set(v, "fontcolor", n.color.lightness() > 150 ? QStringLiteral("black") : QStringLiteral("white"));
    set(v, "fontname", QStringLiteral("DejaVu Sans"));
    set(v, "fontsize", QStringLiteral("11"));
    nodes[n.id] = v;
  }
  std::vector<Agedge_t*> edges;
  for (const auto& e : input.edges) {
    Agedge_t* a = agedge(g, nodes.at(e.from), nodes.at(e.to), nullptr, 1);
    set(a, "label", e.label);
    set(a, "fontname", QStringLiteral("DejaVu Sans"));
    set(a, "fontsize", QStringLiteral("10"));
    set(a, "color", edgeColor(e.kind));
    set(a, "fontcolor", edgeColor(e.kind));
    if (e.kind == GraphInput::Edge::Kind::Implied) set(a, "style", QStringLiteral("dashed"));
    if (e.kind == GraphInput::Edge::Kind::Pruned) {
      set(a, "style", QStringLiteral("dotted,bold"));
      set(a, "label", QStringLiteral("✗ ") + e.label);
    }
    edges.push_back(a);
  }
  gvLayout(gvc, g, "dot");
  const boxf bb = GD_bb(g);
  const double top = bb.UR.y;
  auto toQt = [top](pointf p) { return QPointF(p.x, top - p.y); };  // Graphviz's y goes up
  out.bounds = QRectF(QPointF(bb.LL.x, 0), QPointF(bb.UR.x, top - bb.LL.y));
  for (const auto& n : input.nodes) {
    Agnode_t* v = nodes.at(n.id);
    const QPointF c = toQt(ND_coord(v));
    const double w = ND_width(v) * 72, h = ND_height(v) * 72;
    out.nodes.push_back({n.id, QRectF(c.x() - w / 2, c.y() - h / 2, w, h), n.label, n.color});
  }
  for (size_t i = 0; i < edges.size(); ++i) {
    GraphLayout::Edge e;
    e.label = input.edges[i].label;
    e.kind = input.edges[i].kind;
    e.from = input.edges[i].from;
    e.to = input.edges[i].to;
    const splines* spl = ED_spl(edges[i]);
    if (spl && spl->size > 0) {
      const bezier& b = spl->list[0];
      e.path.moveTo(toQt(b.list[0]));
      for (size_t k = 1; k + 2 < b.size; k += 3) e.path.cubicTo(toQt(b.list[k]), toQt(b.list[k + 1]), toQt(b.list[k + 2]));
      e.headFrom = toQt(b.list[b.size - 1]);
      e.headTo = b.eflag ? toQt(b.ep) : e.headFrom;
    }
    if (ED_label(edges[i])) e.labelAt = toQt(ED_label(edges[i])->pos);
    out.edges.push_back(e);
  }
  out.dot = render(gvc, g, "dot");
  out.svg = render(gvc, g, "svg");
  gvFreeLayout(gvc, g);
  agclose(g);
  gvFreeContext(gvc);
  return out;
}

GraphInput graphInputOf(const Dataset& ds, const SceneGraph& g, const std::vector<GraphTriplet>& triplets, const std::vector<PrunedTriplet>* pruned) {
  GraphInput in;
  std::set<int> used;
  std::set<std::tuple<int, int, int>> removed;
  if (pruned)
    for (const PrunedTriplet& p : *pruned) removed.insert({p.s, p.p, p.o});
  for (const GraphTriplet& t : triplets) {
    used.insert(t.triplet.s);
    used.insert(t.triplet.o);
    in.edges.push_back({t.triplet.s, t.triplet.o, QString::fromStdString(ds.predicates.name(t.triplet.p)),
                        removed.count({t.triplet.s, t.triplet.p, t.triplet.o}) ? GraphInput::Edge::Kind::Pruned
                        : t.triplet.implied                                    ? GraphInput::Edge::Kind::Implied
                        : t.matched                                            ? GraphInput::Edge::Kind::Matched
                                                                               : GraphInput::Edge::Kind::Unmatched});
  }
  for (int o : used) in.nodes.push_back({o, QString::fromStdString(objectLabel(ds.classes, g, o)), objectColor(o)});
  return in;
}

}  // namespace ogsgg
