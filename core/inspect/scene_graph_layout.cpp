#include "core/inspect/scene_graph_layout.h"

#include <map>
#include <mutex>

#include <graphviz/gvc.h>

namespace ogsgg {
namespace {

// One context for the whole process, never freed. Graphviz 2.42's pango plugin keeps a pointer to the
// last font name it measured in a static; that name belongs to the context's font table, so freeing a
// context and making another leaves the plugin comparing against freed memory (AddressSanitizer finds
// it on the second layout). Graphviz is not thread-safe either: every use holds the mutex.
std::mutex& graphvizMutex() {
  static std::mutex m;
  return m;
}
GVC_t* graphvizContext() {
  static GVC_t* const gvc = gvContext();
  return gvc;
}

void set(void* object, const char* name, const std::string& value) {
  agsafeset(object, const_cast<char*>(name), const_cast<char*>(value.c_str()), const_cast<char*>(""));
}

// A label shown as written: Graphviz reads \N, \G, \E, \T, \H, \n, \l and \r in labels as escapes (a class named
// "a\Nb" would show the node's id), so every backslash is doubled.
std::string literalLabel(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    if (c == '\\') out += '\\';
    out += c;
  }
  return out;
}

std::string render(GVC_t* gvc, Agraph_t* g, const char* format) {
  char* data = nullptr;
  unsigned int length = 0;
  std::string text;
  if (gvRenderData(gvc, g, format, &data, &length) == 0 && data) text.assign(data, length);
  if (data) gvFreeRenderData(data);
  return text;
}

}  // namespace

SceneGraphLayout layoutSceneGraph(const SceneGraphDrawing& in) {
  std::lock_guard lock(graphvizMutex());
  GVC_t* gvc = graphvizContext();
  SceneGraphLayout out;
  Agraph_t* g = agopen(const_cast<char*>("scene"), Agdirected, nullptr);
  set(g, "rankdir", "LR");
  set(g, "nodesep", "0.35");
  set(g, "ranksep", "0.9");
  set(g, "fontname", "DejaVu Sans");
  std::map<int, Agnode_t*> nodes;
  for (const auto& n : in.nodes) {
    Agnode_t* v = agnode(g, const_cast<char*>(std::to_string(n.id).c_str()), 1);
    set(v, "label", literalLabel(n.label));
    set(v, "shape", "box");
    set(v, "style", "rounded,filled");
    set(v, "fillcolor", n.color.hex());
    set(v, "fontcolor", n.color.lightness() > 150 ? "black" : "white");
    set(v, "fontname", "DejaVu Sans");
    set(v, "fontsize", "11");
    nodes[n.id] = v;
  }
  std::vector<Agedge_t*> edges;
  for (const auto& e : in.edges) {
    auto from = nodes.find(e.from), to = nodes.find(e.to);
    if (from == nodes.end() || to == nodes.end()) continue;  // an edge to a node not drawn
    Agedge_t* a = agedge(g, from->second, to->second, nullptr, 1);
    const std::string color = edgeColor(e.kind).hex();
    set(a, "label", literalLabel(e.kind == EdgeKind::Pruned ? "✗ " + e.label : e.label));
    set(a, "fontname", "DejaVu Sans");
    set(a, "fontsize", "10");
    set(a, "color", color);
    set(a, "fontcolor", color);
    if (e.kind == EdgeKind::Implied) set(a, "style", "dashed");
    if (e.kind == EdgeKind::Pruned) set(a, "style", "dotted,bold");
    edges.push_back(a);
    SceneGraphLayout::Edge le;
    le.label = e.label;
    le.kind = e.kind;
    le.from = e.from;
    le.to = e.to;
    out.edges.push_back(std::move(le));
  }
  gvLayout(gvc, g, "dot");
  const boxf bb = GD_bb(g);
  const double top = bb.UR.y;
  auto flip = [&](pointf p) { return Point{p.x - bb.LL.x, top - p.y}; };  // Graphviz's y goes up
  out.width = bb.UR.x - bb.LL.x;
  out.height = bb.UR.y - bb.LL.y;
  for (const auto& n : in.nodes) {
    Agnode_t* v = nodes.at(n.id);
    const Point c = flip(ND_coord(v));
    const double w = ND_width(v) * 72, h = ND_height(v) * 72;
    out.nodes.push_back({n.id, c.x - w / 2, c.y - h / 2, w, h, n.label, n.color});
  }
  for (size_t i = 0; i < edges.size(); ++i) {
    SceneGraphLayout::Edge& e = out.edges[i];
    const splines* spl = ED_spl(edges[i]);
    if (spl && spl->size > 0 && spl->list[0].size > 0) {
      const bezier& b = spl->list[0];
      for (size_t k = 0; k < b.size; ++k) e.spline.push_back(flip(b.list[k]));
      e.headFrom = e.spline.back();
      e.headTo = b.eflag ? flip(b.ep) : e.headFrom;
    }
    if (ED_label(edges[i])) e.labelAt = flip(ED_label(edges[i])->pos);
  }
  out.dot = render(gvc, g, "dot");
  out.svg = render(gvc, g, "svg");
  gvFreeLayout(gvc, g);
  agclose(g);
  return out;
}

}  // namespace ogsgg
