#include "widgets/predict/prediction.h"

#include <algorithm>
#include <cctype>
#include <map>

#include "core/eval/metrics.h"
#include "core/model/feature_backbone.h"
#include "core/ontology/scene_binding.h"
#include "core/util/text.h"

namespace ogsgg {

Result<std::shared_ptr<const LoadedModel>> LoadedModel::load(const std::string& weights, const std::string& vectorsPath) {
  auto m = std::make_shared<LoadedModel>();
  m->path = weights;
  auto model = SceneGraphModel::load(weights);
  if (!model) return model.error();
  m->model = std::make_unique<SceneGraphModel>(std::move(model).value());
  auto vectors = SemanticVectors::load(vectorsPath);
  if (!vectors) return vectors.error();
  m->vectors = std::make_unique<SemanticVectors>(std::move(vectors).value());
  if (m->model->spec().rans()) {
    auto b = makeBackbone(m->model->spec().backbone);
    if (!b) return b.error();
    m->backbone = std::move(b).value();
  }
  return std::shared_ptr<const LoadedModel>(std::move(m));
}

Result<ScoreTable> predictImage(const LoadedModel& m, const Dataset& dataset, const SceneGraph& image, const std::string& imageFile) {
  auto vecs = classVectors(image, dataset.classes.names(), *m.vectors);
  if (!vecs) return vecs.error();
  std::vector<Box> boxes;
  for (const SceneObject& o : image.objects) boxes.push_back(o.box);
  std::optional<FeatureMap> features;
  if (m.backbone && image.objects.size() >= 2) {
    auto f = m.backbone->featuresOfFile(imageFile);
    if (!f) return f.error();
    features = std::move(f).value();
  }
  const ScoreTable raw = m.model->predict(*vecs, boxes, image.width, image.height, features ? &*features : nullptr, {1, {}});
  return adaptScores(raw, columnsByName(m.model->spec().predicates, dataset.predicates.names()));  // model columns -> dataset predicates
}

namespace {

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
                             PostLevel level) {
  const SceneBinding binding = SceneBinding::bind(ontology, dataset.classes, dataset.predicates);
  const PostBinding pb{binding.predicates, binding.classes, binding.predicateOf};
  const PostProcessor none(ontology, pb, PostLevel::None), post(ontology, pb, level);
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
  const std::string base = "urn:ogsgg:scene:" + image.id + ":";
  auto individual = [&](int o) {
    std::string name = objectLabel(ds.classes, image, o);
    std::replace(name.begin(), name.end(), ' ', '_');
    return "<" + base + name + ">";
  };
  std::string out = "@prefix rdf: <http://www.w3.org/1999/02/22-rdf-syntax-ns#> .\n"
                    "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n"
                    "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n\n";
  for (size_t i = 0; i < image.objects.size(); ++i) {
    const int o = static_cast<int>(i);
    const int c = binding.ontologyClass(image.objects[i].cls);
    out += individual(o) + " a owl:NamedIndividual";
    if (c >= 0) out += ", <" + onto.cls(c).iri + ">";
    out += " ;\n    rdfs:label \"" + objectLabel(ds.classes, image, o) + "\" .\n";
  }
  out += "\n";
  for (const GraphTriplet& g : graph) {
    const int p = binding.ontologyProperty(g.triplet.p);
    if (p < 0) continue;
    out += individual(g.triplet.s) + " <" + onto.property(p).iri + "> " + individual(g.triplet.o) + " .\n";
  }
  return out;
}

}  // namespace ogsgg
