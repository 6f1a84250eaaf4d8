#include "core/inspect/image_comparison.h"

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <map>
#include <set>
#include <tuple>

#include "core/eval/metrics.h"
#include "core/ontology/scene_binding.h"
#include "core/util/text.h"

namespace ogsgg {

namespace {

// Names from a dataset can hold anything: an IRI part keeps letters, digits, '-', '.', '_' and UTF-8,
// spaces become '_', the rest is percent-encoded; a string literal escapes quotes, backslashes, controls.
std::string iriPart(const std::string& s) {
  static const char* hex = "0123456789ABCDEF";
  std::string out;
  for (unsigned char c : s) {
    if (std::isalnum(c) || c == '-' || c == '.' || c == '_' || c >= 0x80) out += static_cast<char>(c);
    else if (c == ' ') out += '_';
    else out += {'%', hex[c >> 4], hex[c & 15]};
  }
  return out;
}

std::string turtleString(const std::string& s) {
  std::string out;
  for (unsigned char c : s) {
    if (c == '"' || c == '\\') out += {'\\', static_cast<char>(c)};
    else if (c == '\n') out += "\\n";
    else if (c < 0x20 || c == 0x7f) {
      char u[8];
      std::snprintf(u, sizeof u, "\\u%04X", c);
      out += u;
    } else out += static_cast<char>(c);
  }
  return out;
}

std::vector<GraphTriplet> marked(const PostResult& r, const SceneGraph& image) {
  std::vector<GraphTriplet> out;
  for (const RankedTriplet& t : r.ranked) out.push_back({t, image.hasTriplet({t.s, t.p, t.o})});
  return out;
}

double recallOf(const SceneGraph& image, const PostResult& ranked, int P, int K, int k, bool mean) {
  MetricsAccumulator acc(P, {K}, k, RecallDivisor::MinKGt);
  acc.add(static_cast<int>(image.objects.size()), image.triplets, std::vector<bool>(image.triplets.size(), false), ranked);
  const MetricValues v = acc.values(K);
  return 100.0 * (mean ? v.meanRecall : v.recall);
}

}  // namespace

ImageComparison compareImage(const Ontology& ontology, const Dataset& dataset, const SceneGraph& image, const ScoreTable& scores, int K, int k,
                             PostLevel level, Semantics semantics) {
  const SceneBinding binding = SceneBinding::bind(ontology, dataset.classes, dataset.predicates);
  const PostBinding pb{binding.predicates, binding.classes, binding.predicateOf};
  const PostProcessor none(ontology, pb, PostLevel::None), post(ontology, pb, level, ImpliedTriplets::Free, semantics);
  ImageComparison c;
  PostResult base, pruned;
  none.run(image, scores, k, K, base);
  post.run(image, scores, k, K, pruned, true);
  c.baseline = marked(base, image);
  c.ogsgg = marked(pruned, image);
  c.pruned = pruned.pruned;
  const int P = dataset.predicates.size();
  // Metrics as `ogsgg evaluate` computes them for this one image, at k = 1 and k = P.
  for (int kk : {1, P}) {
    PostResult b, o;
    none.run(image, scores, kk, 0, b);
    post.run(image, scores, kk, 0, o);
    const bool one = kk == 1;
    (one ? c.baselineMetrics.recallK1 : c.baselineMetrics.recallKP) = recallOf(image, b, P, K, kk, false);
    (one ? c.baselineMetrics.meanRecallK1 : c.baselineMetrics.meanRecallKP) = recallOf(image, b, P, K, kk, true);
    (one ? c.ogsggMetrics.recallK1 : c.ogsggMetrics.recallKP) = recallOf(image, o, P, K, kk, false);
    (one ? c.ogsggMetrics.meanRecallK1 : c.ogsggMetrics.meanRecallKP) = recallOf(image, o, P, K, kk, true);
  }
  return c;
}


std::string captions(const Dataset& ds, const SceneGraph& image, const std::vector<GraphTriplet>& graph) {
  std::map<int, std::vector<std::string>> bySubject;
  for (const GraphTriplet& g : graph) {
    if (g.triplet.implied) continue;
    if (matchKey(ds.classes.name(image.objects.at(static_cast<size_t>(g.triplet.s)).cls)) != "person") continue;
    bySubject[g.triplet.s].push_back("is " + ds.predicates.name(g.triplet.p) + " " + objectLabel(ds.classes, image, g.triplet.o));
  }
  std::string out;
  for (const auto& [s, phrases] : bySubject) {
    std::string subject = objectLabel(ds.classes, image, s);
    subject[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(subject[0])));
    for (const std::string& p : phrases) out += subject + " " + p + ". ";
  }
  if (!out.empty()) out.pop_back();
  return out;
}

std::string sceneTurtle(const Ontology& onto, const Dataset& ds, const SceneGraph& image, const std::vector<GraphTriplet>& graph) {
  const SceneBinding binding = SceneBinding::bind(onto, ds.classes, ds.predicates);
  const std::string base = "urn:ogsgg:scene:" + iriPart(image.id) + ":";
  auto individual = [&](int o) { return "<" + base + iriPart(objectLabel(ds.classes, image, o)) + ">"; };
  std::string out = "@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .\n"
                    "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
                    "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n\n";
  for (size_t i = 0; i < image.objects.size(); ++i) {
    const int o = static_cast<int>(i);
    const int c = binding.ontologyClass(image.objects[i].cls);
    out += individual(o) + " a owl:NamedIndividual";
    if (c >= 0) out += ", <" + onto.cls(c).iri + ">";
    out += " ;\n    rdfs:label \"" + turtleString(objectLabel(ds.classes, image, o)) + "\" .\n";
  }
  out += "\n";
  for (const GraphTriplet& g : graph) {
    const int p = binding.ontologyProperty(g.triplet.p);
    if (p < 0) continue;
    out += individual(g.triplet.s) + " <" + onto.property(p).iri + "> " + individual(g.triplet.o) + " .\n";
  }
  return out;
}

std::string prunedLine(const Dataset& ds, const SceneGraph& image, const PrunedTriplet& p) {
  char score[32];
  std::snprintf(score, sizeof score, "%.2f", static_cast<double>(p.score));
  std::string line = objectLabel(ds.classes, image, p.s) + " " + ds.predicates.name(p.p) + " " + objectLabel(ds.classes, image, p.o) + " (" + score +
                     "): " + p.axiom;
  if (p.conflict)
    line += "; conflicts with " + objectLabel(ds.classes, image, p.conflict->s) + " " + ds.predicates.name(p.conflict->p) + " " +
            objectLabel(ds.classes, image, p.conflict->o);
  return line;
}

std::string metricsMarkdown(const ImageComparison& c, int K) {
  const std::string k = std::to_string(K);
  const struct {
    std::string name;
    double baseline, ogsgg;
  } rows[] = {{"R@" + k + ", k=1", c.baselineMetrics.recallK1, c.ogsggMetrics.recallK1},
              {"R@" + k + ", k=P", c.baselineMetrics.recallKP, c.ogsggMetrics.recallKP},
              {"mR@" + k + ", k=1", c.baselineMetrics.meanRecallK1, c.ogsggMetrics.meanRecallK1},
              {"mR@" + k + ", k=P", c.baselineMetrics.meanRecallKP, c.ogsggMetrics.meanRecallKP}};
  std::string out = "| metric | baseline | OG-SGG | Δ |\n|---|---:|---:|---:|\n";
  for (const auto& r : rows) {
    char line[160];
    std::snprintf(line, sizeof line, "| %s | %.1f | %.1f | %+.1f |\n", r.name.c_str(), r.baseline, r.ogsgg, r.ogsgg - r.baseline);
    out += line;
  }
  return out;
}

std::string prunedMarkdown(const Dataset& ds, const SceneGraph& image, const ImageComparison& c, PostLevel level) {
  std::string out = "# Pruned by OG-SGG (" + std::string(postLevelName(level)) + "), image " + image.id + "\n\n";
  if (c.pruned.empty()) return out + "Nothing was pruned.\n";
  for (const PrunedTriplet& p : c.pruned) out += "- " + prunedLine(ds, image, p) + "\n";
  return out;
}

SceneGraphDrawing drawingOf(const Dataset& ds, const SceneGraph& image, const std::vector<GraphTriplet>& triplets, const std::vector<PrunedTriplet>* pruned) {
  SceneGraphDrawing d;
  std::set<int> used;
  std::set<std::tuple<int, int, int>> removed;
  if (pruned)
    for (const PrunedTriplet& p : *pruned) removed.insert({p.s, p.p, p.o});
  for (const GraphTriplet& t : triplets) {
    used.insert(t.triplet.s);
    used.insert(t.triplet.o);
    const EdgeKind kind = removed.count({t.triplet.s, t.triplet.p, t.triplet.o}) ? EdgeKind::Pruned
                          : t.triplet.implied                                    ? EdgeKind::Implied
                          : t.matched                                            ? EdgeKind::Matched
                                                                                 : EdgeKind::Unmatched;
    d.edges.push_back({t.triplet.s, t.triplet.o, ds.predicates.name(t.triplet.p), kind});
  }
  for (int o : used) d.nodes.push_back({o, objectLabel(ds.classes, image, o), objectColor(o)});
  return d;
}

ComparisonLayouts layoutComparison(const Dataset& dataset, const SceneGraph& image, const ImageComparison& comparison) {
  return {layoutSceneGraph(drawingOf(dataset, image, comparison.baseline, &comparison.pruned)), layoutSceneGraph(drawingOf(dataset, image, comparison.ogsgg))};
}

}  // namespace ogsgg
