// Post-processing (OG-SGG §3.3) and the paper's metrics (§4.4) on numpy score arrays:
// PostProcessor / post_process() and Evaluator, the same code as `ogsgg evaluate`.

#include <algorithm>
#include <limits>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/eval/metrics.h"
#include "core/eval/post_processor.h"
#include "core/ontology/scene_binding.h"
#include "python/src/py_common.h"

namespace ogsgg::python {

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using IntArray = py::array_t<int, py::array::c_style | py::array::forcecast>;

// An array of integer ids or indices, as given: floats are refused (forcecast truncated 1.9 to 1) and values outside
// a C int are refused (an int64 of 2^32 + 2 became 2). An empty list (numpy makes it float64) is fine.
IntArray strictInts(const py::handle& value, const std::string& name) {
  py::array a = py::array::ensure(value);
  if (!a) throw py::type_error(name + ": expected an array of integers");
  const char kind = a.dtype().kind();
  if (a.size() > 0 && kind != 'i' && kind != 'u' && kind != 'b')
    throw py::type_error(name + ": expected integers, got dtype " + py::str(a.dtype()).cast<std::string>() + " (a fraction would be cut off)");
  const auto wide = py::array_t<int64_t, py::array::c_style | py::array::forcecast>::ensure(a);
  if (!wide) throw py::type_error(name + ": expected an array of integers");
  const int64_t* v = wide.data();
  for (py::ssize_t i = 0; i < wide.size(); ++i)
    if (v[i] < std::numeric_limits<int>::min() || v[i] > std::numeric_limits<int>::max() ||
        (kind == 'u' && a.itemsize() == 8 && v[i] < 0))
      throw py::value_error(name + ": value " + std::to_string(v[i]) + " (element " + std::to_string(i) + ") is out of range");
  return IntArray::ensure(wide);
}

PostLevel levelOf(const std::string& name) { return unwrap(parsePostLevel(name)); }
ImpliedTriplets impliedOf(const std::string& name) { return unwrap(parseImplied(name)); }

/** A score array [n(n-1), P] copied into a table (NaN: not allowed). */
ScoreTable tableOf(const FloatArray& scores, int objects, int predicates, const std::string& what) {
  const int rows = objects * (objects - 1);
  if (scores.ndim() != 2 || scores.shape(0) != rows || scores.shape(1) != predicates)
    raise(what + ": scores must have shape (" + std::to_string(rows) + ", " + std::to_string(predicates) + ") for " + std::to_string(objects) +
          " objects, got " + (scores.ndim() == 2 ? "(" + std::to_string(scores.shape(0)) + ", " + std::to_string(scores.shape(1)) + ")"
                                                 : std::to_string(scores.ndim()) + " dimensions"));
  ScoreTable table(objects, predicates);
  std::copy(scores.data(), scores.data() + scores.size(), table.data().begin());
  return table;
}

int objectsForRows(py::ssize_t rows, const std::string& what) {
  const int n = ScoreTable::objectsForRows(static_cast<size_t>(rows));
  if (n < 0) raise(what + ": " + std::to_string(rows) + " score rows is no n(n-1)");
  return n;
}

/** The ontology bound to a class and a predicate vocabulary, and one PostProcessor per level. */
class BoundPost {
 public:
  BoundPost(std::shared_ptr<const Ontology> onto, const Vocabulary& classes, const Vocabulary& predicates, ImpliedTriplets implied = ImpliedTriplets::Free)
      : m_onto(std::move(onto)), m_implied(implied) {
    const SceneBinding b = SceneBinding::bind(*m_onto, classes, predicates);
    m_binding = {b.predicates, b.classes, b.predicateOf};
    m_problems = b.problems;
  }
  const PostProcessor& at(PostLevel level) {
    auto it = m_post.find(level);
    if (it == m_post.end()) it = m_post.emplace(level, std::make_unique<PostProcessor>(*m_onto, m_binding, level, m_implied)).first;
    return *it->second;
  }
  const std::vector<std::string>& problems() const { return m_problems; }

 private:
  std::shared_ptr<const Ontology> m_onto;
  ImpliedTriplets m_implied;
  PostBinding m_binding;
  std::vector<std::string> m_problems;
  std::map<PostLevel, std::unique_ptr<PostProcessor>> m_post;
};

py::dict resultDict(const PostResult& r, const std::vector<std::string>& predicates) {
  const auto m = static_cast<py::ssize_t>(r.ranked.size());
  IntArray triplets({m, py::ssize_t{3}});
  py::array_t<float> scores(m);
  py::array_t<bool> implied(m);
  auto t = triplets.mutable_unchecked<2>();
  auto s = scores.mutable_unchecked<1>();
  auto im = implied.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < m; ++i) {
    const RankedTriplet& x = r.ranked[static_cast<size_t>(i)];
    t(i, 0) = x.s, t(i, 1) = x.p, t(i, 2) = x.o;
    s(i) = x.score;
    im(i) = x.implied;
  }
  py::list pruned;
  for (const PrunedTriplet& p : r.pruned) {
    py::dict d;
    d["s"] = p.s, d["p"] = p.p, d["o"] = p.o, d["predicate"] = predicates.at(static_cast<size_t>(p.p));
    d["score"] = p.score;
    d["axiom"] = p.axiom;
    d["conflict"] = p.conflict ? py::object(py::make_tuple(p.conflict->s, p.conflict->p, p.conflict->o)) : py::object(py::none());
    pruned.append(d);
  }
  py::dict out;
  out["triplets"] = triplets;
  out["scores"] = scores;
  out["implied"] = implied;
  out["pruned"] = pruned;
  return out;
}

/** ogsgg.PostProcessor: the ontology bound once to a class vocabulary and score columns, for a loop over images. */
class PyPostProcessor {
 public:
  PyPostProcessor(std::shared_ptr<const Ontology> onto, std::vector<std::string> classes, std::optional<std::vector<std::string>> predicates,
                  const std::string& level, const std::string& implied)
      : m_classes(std::move(classes)),
        m_predicates(predicates ? std::move(*predicates) : predicateLabels(*onto)),
        m_level(levelOf(level)),
        m_post(std::move(onto), m_classes, m_predicates, impliedOf(implied)) {}

  py::dict run(const FloatArray& scores, const IntArray& objectClasses, std::optional<int> k, int limit, bool explain) {
    SceneGraph image;
    image.id = "scores";
    for (py::ssize_t i = 0; i < objectClasses.size(); ++i) {
      const int c = objectClasses.data()[i];
      if (c < 0 || c >= m_classes.size()) raise("classes[" + std::to_string(i) + "] = " + std::to_string(c) + " is no class id");
      image.objects.push_back({c, {}});
    }
    const int P = m_predicates.size();
    if (image.objects.size() < 2) raise("post-processing needs at least two objects");
    const ScoreTable table = tableOf(scores, static_cast<int>(image.objects.size()), P, "post_process");
    const int kk = k.value_or(P);
    if (kk < 1) raise("k must be at least 1");
    if (limit < 0) raise("limit must be 0 (all) or more");
    PostResult r;
    {
      const PostProcessor& post = m_post.at(m_level);
      py::gil_scoped_release unlocked;
      post.run(image, table, kk, limit, r, explain);
    }
    return resultDict(r, m_predicates.names());
  }
  /** Per-object class names to ids of this processor's class vocabulary. */
  std::vector<int> idsOf(const std::vector<std::string>& names) const {
    std::vector<int> ids;
    for (const std::string& n : names) {
      const auto id = m_classes.find(n);
      if (!id) raise("class \"" + n + "\" is not among the post-processor's classes");
      ids.push_back(*id);
    }
    return ids;
  }
  const std::vector<std::string>& problems() const { return m_post.problems(); }
  std::vector<std::string> classes() const { return m_classes.names(); }
  std::vector<std::string> predicates() const { return m_predicates.names(); }

 private:
  Vocabulary m_classes, m_predicates;
  PostLevel m_level;
  BoundPost m_post;
};

py::dict postProcess(const py::object& ontology, const FloatArray& scores, const std::vector<std::string>& classes,
                     const std::string& level, std::optional<std::vector<std::string>> predicates, std::optional<int> k, int limit, bool explain,
                     const std::string& implied) {
  std::vector<std::string> unique;
  for (const std::string& c : classes)
    if (std::find(unique.begin(), unique.end(), c) == unique.end()) unique.push_back(c);
  PyPostProcessor post(ontologyArg(ontology, "ontology"), unique, std::move(predicates), level, implied);
  const std::vector<int> ids = post.idsOf(classes);
  return post.run(scores, IntArray(static_cast<py::ssize_t>(ids.size()), ids.data()), k, limit, explain);
}

/** ogsgg.Evaluator: MetricsAccumulator per (level, k), fed one image at a time, as evaluate() does. */
class Evaluator {
 public:
  Evaluator(const py::object& predicates, std::vector<int> Ks, const std::vector<py::object>& ks, const std::string& divisor,
            const py::object& ontology, std::optional<std::vector<std::string>> classes,
            std::optional<std::vector<std::string>> levels, const std::optional<std::vector<std::vector<std::string>>>& train,
            const std::string& implied)
      : m_implied(impliedOf(implied)) {
    const std::shared_ptr<const Ontology> onto = ontologyArg(ontology, "ontology", true);
    if (py::isinstance<py::int_>(predicates)) {
      const long long P = predicates.cast<long long>();
      if (P < 1 || P > 100000) raise("predicates: between 1 and 100,000 predicates, got " + std::to_string(P));
      for (int p = 0; p < static_cast<int>(P); ++p) m_predicates.add(std::to_string(p));
    } else {
      const auto names = predicates.cast<std::vector<std::string>>();
      for (size_t i = 0; i < names.size(); ++i)
        for (size_t j = 0; j < i; ++j)
          if (names[i] == names[j])  // (they would merge into one column silently)
            raise("predicates: \"" + names[i] + "\" is given twice (columns " + std::to_string(j) + " and " + std::to_string(i) + ")");
      m_predicates = Vocabulary(names);
    }
    const int P = m_predicates.size();
    if (P < 1) raise("Evaluator: give the predicates (names, or their number)");
    if (Ks.empty()) raise("K: give at least one K");
    for (int K : Ks)
      if (K < 1) raise("K: K must be at least 1, got " + std::to_string(K));
    std::sort(Ks.begin(), Ks.end());
    if (std::adjacent_find(Ks.begin(), Ks.end()) != Ks.end()) raise("K: each K once (a K given twice would be reported twice)");
    m_Ks = Ks;
    for (const py::object& k : ks) {
      if (py::isinstance<py::str>(k) && k.cast<std::string>() == "P") m_ks.push_back(P);
      else if (py::isinstance<py::int_>(k) && k.cast<int>() >= 1) m_ks.push_back(k.cast<int>());
      else raise("k: each graph constraint is a positive integer or \"P\"");
    }
    if (m_ks.empty()) raise("k: give at least one graph constraint");
    m_ks.erase(std::unique(m_ks.begin(), m_ks.end()), m_ks.end());
    if (divisor == "min") m_divisor = RecallDivisor::MinKGt;
    else if (divisor == "gt") m_divisor = RecallDivisor::Gt;
    else raise("divisor must be \"min\" (min(K, |GT|), the paper's) or \"gt\" (|GT|)");
    if (classes) m_classes = Vocabulary(*classes);
    for (const std::string& l : levels.value_or(onto ? std::vector<std::string>{"none", "constraints", "axioms"} : std::vector<std::string>{"none"}))
      m_levels.push_back(levelOf(l));
    if (m_levels.empty()) raise("levels: give at least one of \"none\", \"constraints\", \"axioms\" (an empty list reports nothing)");
    const bool needsOntology = std::any_of(m_levels.begin(), m_levels.end(), [](PostLevel l) { return l != PostLevel::None; });
    if (needsOntology && !onto) raise("Evaluator: the constraints and axioms levels need ontology=");
    if (needsOntology && !classes) raise("Evaluator: the constraints and axioms levels need classes= (the class names the images' ids index)");
    if (onto) {
      if (!classes) m_classes = Vocabulary(std::vector<std::string>{});
      m_post.emplace(std::move(onto), m_classes, m_predicates, m_implied);
    }
    if (train) {
      if (!classes) raise("Evaluator: zR@K (train=) needs classes=");
      m_train.emplace();
      for (const auto& t : *train) {
        if (t.size() != 3) raise("train: each training triplet is (subject class, predicate, object class)");
        m_train->add(t[0], t[1], t[2]);
      }
    }
    for (size_t l = 0; l < m_levels.size(); ++l)
      for (int k : m_ks) m_acc.emplace(std::pair(l, k), MetricsAccumulator(P, m_Ks, k, m_divisor));
  }

  void add(const FloatArray& scores, const py::object& gt, const py::object& classArg) {
    const std::optional<IntArray> classes = classArg.is_none() ? std::nullopt : std::optional<IntArray>(strictInts(classArg, "classes"));
    SceneGraph image;
    image.id = std::to_string(m_images + m_skipped);
    if (py::isinstance<py::dict>(gt)) {
      readImage(gt.cast<py::dict>(), image);
    } else {
      const IntArray t = strictInts(gt, "gt");
      if (!t || (t.size() > 0 && (t.ndim() != 2 || t.shape(1) != 3))) raise("add: gt is an og-sgg image dict or an int array [m, 3] of (s, p, o)");
      const int n = classes ? static_cast<int>(classes->size()) : (scores.ndim() == 2 ? objectsForRows(scores.shape(0), "add") : 0);
      for (int i = 0; i < n; ++i) image.objects.push_back({classes ? classes->data()[i] : -1, {}});
      for (py::ssize_t i = 0; i < (t.size() > 0 ? t.shape(0) : 0); ++i) image.triplets.push_back({t.at(i, 0), t.at(i, 1), t.at(i, 2)});
    }
    const int n = static_cast<int>(image.objects.size()), P = m_predicates.size();
    for (const SceneObject& o : image.objects)
      if ((m_post || m_train) && (o.cls < 0 || o.cls >= m_classes.size()))
        raise("add: image " + image.id + ": class id " + std::to_string(o.cls) + " is not among the " + std::to_string(m_classes.size()) + " classes");
    for (const Triplet& t : image.triplets)
      if (t.s < 0 || t.s >= n || t.o < 0 || t.o >= n || t.s == t.o || t.p < 0 || t.p >= P)
        raise("add: image " + image.id + ": triplet (" + std::to_string(t.s) + ", " + std::to_string(t.p) + ", " + std::to_string(t.o) +
              ") does not fit " + std::to_string(n) + " objects and " + std::to_string(P) + " predicates");
    if (n < 2 || image.triplets.empty()) {
      ++m_skipped;
      return;
    }
    const ScoreTable table = tableOf(scores, n, P, "add: image " + image.id);
    std::vector<bool> zero;
    if (m_train)
      for (const Triplet& t : image.triplets)
        zero.push_back(!m_train->contains(m_classes.name(image.objects[static_cast<size_t>(t.s)].cls), m_predicates.name(t.p),
                                          m_classes.name(image.objects[static_cast<size_t>(t.o)].cls)));
    std::vector<const PostProcessor*> posts;
    for (PostLevel l : m_levels) posts.push_back(m_post ? &m_post->at(l) : nullptr);
    py::gil_scoped_release unlocked;
    // Without the GIL two Python threads may feed one evaluator: their images are added one at a time.
    const std::lock_guard lock(m_mutex);
    PostResult ranked;
    for (size_t l = 0; l < m_levels.size(); ++l)
      for (int k : m_ks) {
        if (posts[l]) posts[l]->run(image, table, k, m_Ks.back(), ranked);
        else rankUnprocessed(image, table, k, ranked);
        m_acc.at({l, k}).add(n, image.triplets, zero, ranked);
      }
    ++m_images;
  }

  /** The same document as `ogsgg evaluate -o report.json`, without the variant names. */
  py::dict result() const {
    const std::lock_guard lock(m_mutex);  // an add() in another thread may be running without the GIL
    py::dict out;
    out["predicates"] = m_predicates.names();
    out["K"] = m_Ks;
    out["k"] = m_ks;
    out["divisor"] = m_divisor == RecallDivisor::MinKGt ? "min(K, |GT|)" : "|GT|";
    out["images_evaluated"] = m_images;
    out["images_skipped"] = m_skipped;
    py::list rows;
    for (size_t l = 0; l < m_levels.size(); ++l) {
      py::list metrics;
      for (int k : m_ks)
        for (int K : m_Ks) {
          const MetricValues v = m_acc.at({l, k}).values(K);
          py::dict per;
          for (size_t p = 0; p < v.perPredicate.size(); ++p)
            per[py::str(m_predicates.name(static_cast<int>(p)))] = std::isnan(v.perPredicate[p]) ? py::object(py::none()) : py::object(py::float_(v.perPredicate[p]));
          py::dict m;
          m["k"] = k, m["K"] = K, m["R"] = v.recall, m["mR"] = v.meanRecall, m["R_global"] = v.recallGlobal, m["images"] = v.images;
          m["per_predicate_R"] = per;
          if (m_train) m["zR"] = v.zeroShot, m["zR_global"] = v.zeroShotGlobal, m["zero_shot_images"] = v.zeroShotImages;
          metrics.append(m);
        }
      py::dict row;
      row["post"] = postLevelName(m_levels[l]);
      if (m_levels[l] == PostLevel::Axioms) row["implied"] = impliedName(m_implied);
      row["metrics"] = metrics;
      rows.append(row);
    }
    out["rows"] = rows;
    return out;
  }
  size_t images() const {
    const std::lock_guard lock(m_mutex);
    return m_images;
  }
  size_t skipped() const { return m_skipped; }

 private:
  void readImage(const py::dict& d, SceneGraph& image) const {
    try {
      if (d.contains("id")) image.id = py::str(d["id"]).cast<std::string>();
      for (const py::handle o : d["objs"].cast<py::list>()) image.objects.push_back({o["v"].cast<int>(), {}});
      if (d.contains("rels"))
        for (const py::handle r : d["rels"].cast<py::list>())
          for (const py::handle p : r["v"].cast<py::list>()) image.addTriplet({r["si"].cast<int>(), p.cast<int>(), r["di"].cast<int>()});
    } catch (const py::error_already_set& e) {
      raise("add: image " + image.id + " is not an og-sgg image dict ({\"objs\": [{\"v\"}], \"rels\": [{\"si\", \"di\", \"v\"}]}): " + e.what());
    } catch (const py::cast_error& e) {
      raise("add: image " + image.id + " is not an og-sgg image dict ({\"objs\": [{\"v\"}], \"rels\": [{\"si\", \"di\", \"v\"}]}): " + e.what());
    }
  }
  // The "none" level without an ontology: a PostProcessor at PostLevel::None never reads it, so any bound one will do.
  void rankUnprocessed(const SceneGraph& image, const ScoreTable& table, int k, PostResult& ranked) const {
    static const Ontology* empty = new Ontology();  // no classes, no properties; never destroyed (module lifetime)
    static const PostProcessor* none = new PostProcessor(*empty, PostBinding{}, PostLevel::None);
    none->run(image, table, k, m_Ks.back(), ranked);
  }

  Vocabulary m_predicates, m_classes;
  std::vector<int> m_Ks, m_ks;
  RecallDivisor m_divisor = RecallDivisor::MinKGt;
  ImpliedTriplets m_implied;
  std::vector<PostLevel> m_levels;
  std::optional<BoundPost> m_post;
  std::optional<TrainingTriplets> m_train;
  std::map<std::pair<size_t, int>, MetricsAccumulator> m_acc;
  size_t m_images = 0, m_skipped = 0;
  mutable std::mutex m_mutex;  // guards the accumulators while add() runs without the GIL
};

}  // namespace

void bindEvaluation(py::module_& m) {
  // Methods take their object by reference: called unbound with None (PostProcessor.classes.fget(None)), a
  // pointer would be null; a reference makes it pybind11's TypeError instead.
  py::class_<PyPostProcessor>(m, "PostProcessor", "The ontology bound to a class vocabulary and score columns at one level, for a loop over images")
      .def(py::init([](const py::object& ontology, std::vector<std::string> classes, std::optional<std::vector<std::string>> predicates,
                       const std::string& level, const std::string& implied) {
             return std::make_unique<PyPostProcessor>(ontologyArg(ontology, "ontology"), std::move(classes), std::move(predicates), level, implied);
           }),
           py::arg("ontology"), py::arg("classes"), py::arg("predicates") = py::none(), py::arg("level") = "axioms", py::arg("implied") = "free")
      .def("__call__", [](PyPostProcessor& p, const FloatArray& scores, const py::object& classes, std::optional<int> k, int limit, bool explain) {
             return p.run(scores, strictInts(classes, "classes"), k, limit, explain);
           },
           py::arg("scores"), py::arg("classes"), py::arg("k") = py::none(), py::arg("limit") = 0,
           py::arg("explain") = true, "scores float [n(n-1), P]; classes: the objects' class ids into the processor's classes")
      .def_property_readonly("problems", [](const PyPostProcessor& p) { return p.problems(); }, "names that matched no ontology entity, or several")
      .def_property_readonly("classes", [](const PyPostProcessor& p) { return p.classes(); })
      .def_property_readonly("predicates", [](const PyPostProcessor& p) { return p.predicates(); });
  m.def("post_process", &postProcess, py::arg("ontology"), py::arg("scores"), py::arg("classes"), py::arg("level") = "axioms",
        py::arg("predicates") = py::none(), py::arg("k") = py::none(), py::arg("limit") = 0, py::arg("explain") = true, py::arg("implied") = "free",
        "OG-SGG §3.3 on one image: scores float [n(n-1), P] (pairs (0,1), (0,2), ..., (1,0), ...), classes: the n objects' class names, "
        "predicates: the column names (default: the ontology's). Returns {triplets [m, 3] (s, p, o) best first, scores [m], implied [m], "
        "pruned [{s, p, o, predicate, score, axiom, conflict}]}");
  py::class_<Evaluator>(m, "Evaluator", "R@K, mR@K and zR@K (OG-SGG §4.4), both per-image means and dataset-global, as ogsgg evaluate")
      .def(py::init<const py::object&, std::vector<int>, const std::vector<py::object>&, const std::string&, const py::object&,
                    std::optional<std::vector<std::string>>, std::optional<std::vector<std::string>>,
                    const std::optional<std::vector<std::vector<std::string>>>&, const std::string&>(),
           py::arg("predicates"), py::arg("K") = std::vector<int>{20, 50, 100},
           py::arg("k") = std::vector<py::object>{py::int_(1), py::str("P")}, py::arg("divisor") = "min", py::arg("ontology") = py::none(),
           py::arg("classes") = py::none(), py::arg("levels") = py::none(), py::arg("train") = py::none(), py::arg("implied") = "free")
      .def("add", [](Evaluator& e, const FloatArray& scores, const py::object& gt, const py::object& classes) { e.add(scores, gt, classes); },
           py::arg("scores"), py::arg("gt"), py::arg("classes") = py::none(),
           "One image: scores float [n(n-1), P]; gt an og-sgg image dict, or an int array [m, 3] of (s, p, o) with classes (the n class ids)")
      .def("result", [](const Evaluator& e) { return e.result(); }, "{predicates, K, k, divisor, images_evaluated, images_skipped, rows: [{post, metrics: [...]}]}")
      .def_property_readonly("images_evaluated", [](const Evaluator& e) { return e.images(); })
      .def_property_readonly("images_skipped", [](const Evaluator& e) { return e.skipped(); });
}

}  // namespace ogsgg::python
