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

#include "core/eval/incremental_evaluation.h"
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
Semantics semanticsOf(const std::string& name) { return unwrap(parseSemantics(name)); }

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
  BoundPost(std::shared_ptr<const Ontology> onto, const Vocabulary& classes, const Vocabulary& predicates, ImpliedTriplets implied, Semantics semantics)
      : m_onto(std::move(onto)), m_implied(implied), m_semantics(semantics) {
    const SceneBinding b = SceneBinding::bind(*m_onto, classes, predicates);
    m_binding = {b.predicates, b.classes, b.predicateOf};
    m_problems = b.problems;
  }
  const PostProcessor& at(PostLevel level) {
    auto it = m_post.find(level);
    if (it == m_post.end()) it = m_post.emplace(level, std::make_unique<PostProcessor>(*m_onto, m_binding, level, m_implied, m_semantics)).first;
    return *it->second;
  }
  const std::vector<std::string>& problems() const { return m_problems; }

 private:
  std::shared_ptr<const Ontology> m_onto;
  ImpliedTriplets m_implied;
  Semantics m_semantics;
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
                  const std::string& level, const std::string& implied, const std::string& semantics)
      : m_classes(std::move(classes)),
        m_predicates(predicates ? std::move(*predicates) : predicateLabels(*onto)),
        m_level(levelOf(level)),
        m_post(std::move(onto), m_classes, m_predicates, impliedOf(implied), semanticsOf(semantics)) {}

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
                     const std::string& implied, const std::string& semantics) {
  std::vector<std::string> unique;
  for (const std::string& c : classes)
    if (std::find(unique.begin(), unique.end(), c) == unique.end()) unique.push_back(c);
  PyPostProcessor post(ontologyArg(ontology, "ontology"), unique, std::move(predicates), level, implied, semantics);
  const std::vector<int> ids = post.idsOf(classes);
  return post.run(scores, IntArray(static_cast<py::ssize_t>(ids.size()), ids.data()), k, limit, explain);
}

/** ogsgg.Evaluator: core/eval's IncrementalEvaluation (the one `ogsgg evaluate` runs), fed one image at a time;
 *  here only the Python arguments are read. */
class Evaluator {
 public:
  Evaluator(const py::object& predicates, std::vector<int> Ks, const std::vector<py::object>& ks, const std::string& divisor,
            const py::object& ontology, std::optional<std::vector<std::string>> classes,
            std::optional<std::vector<std::string>> levels, const std::optional<std::vector<std::vector<std::string>>>& train,
            const std::string& implied, const std::string& semantics) {
    std::shared_ptr<const Ontology> onto = ontologyArg(ontology, "ontology", true);
    Vocabulary names;
    if (py::isinstance<py::int_>(predicates)) {
      const long long P = predicates.cast<long long>();
      if (P < 1 || P > 100000) raise("predicates: between 1 and 100,000 predicates, got " + std::to_string(P));
      for (int p = 0; p < static_cast<int>(P); ++p) names.add(std::to_string(p));
    } else {
      std::vector<std::string> given;
      try {
        given = predicates.cast<std::vector<std::string>>();
      } catch (const py::cast_error&) {
        throw py::type_error("predicates: expected the predicate names (a list of str) or their number, got " +
                             py::str(py::type::handle_of(predicates).attr("__name__")).cast<std::string>());
      }
      for (size_t i = 0; i < given.size(); ++i)
        for (size_t j = 0; j < i; ++j)
          if (given[i] == given[j])  // (they would merge into one column silently)
            raise("predicates: \"" + given[i] + "\" is given twice (columns " + std::to_string(j) + " and " + std::to_string(i) + ")");
      names = Vocabulary(given);
    }
    if (names.size() < 1) raise("Evaluator: give the predicates (names, or their number)");
    EvaluationOptions o;
    std::sort(Ks.begin(), Ks.end());
    if (std::adjacent_find(Ks.begin(), Ks.end()) != Ks.end()) raise("K: each K once (a K given twice would be reported twice)");
    o.Ks = Ks;
    for (const py::object& k : ks) {
      if (py::isinstance<py::str>(k) && k.cast<std::string>() == "P") o.ks.push_back(names.size());
      else if (py::isinstance<py::int_>(k) && k.cast<int>() >= 1) o.ks.push_back(k.cast<int>());
      else raise("k: each graph constraint is a positive integer or \"P\"");
    }
    if (o.ks.empty()) raise("k: give at least one graph constraint");
    if (divisor == "min") o.divisor = RecallDivisor::MinKGt;
    else if (divisor == "gt") o.divisor = RecallDivisor::Gt;
    else raise("divisor must be \"min\" (min(K, |GT|), the paper's) or \"gt\" (|GT|)");
    o.implied = impliedOf(implied);
    o.semantics = semanticsOf(semantics);
    o.levels.clear();
    for (const std::string& l : levels.value_or(onto ? std::vector<std::string>{"none", "constraints", "axioms"} : std::vector<std::string>{"none"}))
      o.levels.push_back(levelOf(l));
    const bool needsOntology = std::any_of(o.levels.begin(), o.levels.end(), [](PostLevel l) { return l != PostLevel::None; });
    if (needsOntology && !onto) raise("Evaluator: the constraints and axioms levels need ontology=");
    if (needsOntology && !classes) raise("Evaluator: the constraints and axioms levels need classes= (the class names the images' ids index)");
    std::optional<TrainingTriplets> seen;
    if (train) {
      if (!classes) raise("Evaluator: zR@K (train=) needs classes=");
      seen.emplace();
      for (const auto& t : *train) {
        if (t.size() != 3) raise("train: each training triplet is (subject class, predicate, object class)");
        seen->add(t[0], t[1], t[2]);
      }
    }
    const Vocabulary classNames(classes.value_or(std::vector<std::string>{}));
    m_classesGiven = classes.has_value();
    auto made = IncrementalEvaluation::make(std::move(onto), classNames, names, seen ? &*seen : nullptr, o);
    if (!made) raise("Evaluator: " + made.error().message);
    m_eval.emplace(std::move(made).value());
    m_predicates = names.size();
  }

  void add(const FloatArray& scores, const py::object& gt, const py::object& classArg) {
    const std::optional<IntArray> classes = classArg.is_none() ? std::nullopt : std::optional<IntArray>(strictInts(classArg, "classes"));
    SceneGraph image;
    image.id = std::to_string(m_eval->images() + m_eval->skipped());
    if (py::isinstance<py::dict>(gt)) {
      readImage(gt.cast<py::dict>(), image);
    } else {
      const IntArray t = strictInts(gt, "gt");
      if (!t || (t.size() > 0 && (t.ndim() != 2 || t.shape(1) != 3))) raise("add: gt is an og-sgg image dict or an int array [m, 3] of (s, p, o)");
      const int n = classes ? static_cast<int>(classes->size()) : (scores.ndim() == 2 ? objectsForRows(scores.shape(0), "add") : 0);
      // Without classes= the images' class ids are never read (level "none", no zR@K): class 0 stands in.
      for (int i = 0; i < n; ++i) image.objects.push_back({classes ? classes->data()[i] : (m_classesGiven ? -1 : 0), {}});
      for (py::ssize_t i = 0; i < (t.size() > 0 ? t.shape(0) : 0); ++i) image.triplets.push_back({t.at(i, 0), t.at(i, 1), t.at(i, 2)});
    }
    const int n = static_cast<int>(image.objects.size());
    const ScoreTable table = IncrementalEvaluation::evaluates(image) ? tableOf(scores, n, m_predicates, "add: image " + image.id) : ScoreTable();
    Status added = okStatus();
    {
      py::gil_scoped_release unlocked;
      // Without the GIL two Python threads may feed one evaluator: their images are added one at a time.
      const std::lock_guard lock(m_mutex);
      added = m_eval->add(image, table);
    }
    if (!added) raise("add: " + added.error().message);
  }

  /** The same document as `ogsgg evaluate -o report.json` (core's formatReport), without the variant names. */
  py::object result() const {
    EvaluationReport report;
    {
      const std::lock_guard lock(m_mutex);  // an add() in another thread may be running without the GIL
      if (auto s = m_eval->appendTo(report, ""); !s) raise(s.error().message);
    }
    return py::module_::import("json").attr("loads")(formatReport(report, ReportFormat::Json));
  }
  size_t images() const {
    const std::lock_guard lock(m_mutex);
    return m_eval->images();
  }
  size_t skipped() const {
    const std::lock_guard lock(m_mutex);
    return m_eval->skipped();
  }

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

  std::optional<IncrementalEvaluation> m_eval;
  int m_predicates = 0;
  bool m_classesGiven = false;
  mutable std::mutex m_mutex;  // guards the evaluation while add() runs without the GIL
};

}  // namespace

void bindEvaluation(py::module_& m) {
  // Methods take their object by reference: called unbound with None (PostProcessor.classes.fget(None)), a
  // pointer would be null; a reference makes it pybind11's TypeError instead.
  py::class_<PyPostProcessor>(m, "PostProcessor", "The ontology bound to a class vocabulary and score columns at one level, for a loop over images")
      .def(py::init([](const py::object& ontology, std::vector<std::string> classes, std::optional<std::vector<std::string>> predicates,
                       const std::string& level, const std::string& implied, const std::string& semantics) {
             return std::make_unique<PyPostProcessor>(ontologyArg(ontology, "ontology"), std::move(classes), std::move(predicates), level, implied,
                                                      semantics);
           }),
           py::arg("ontology"), py::arg("classes"), py::arg("predicates") = py::none(), py::arg("level") = "axioms", py::arg("implied") = "free",
           py::arg("semantics") = "restrictions")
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
        py::arg("semantics") = "restrictions",
        "OG-SGG §3.3 on one image: scores float [n(n-1), P] (pairs (0,1), (0,2), ..., (1,0), ...), classes: the n objects' class names, "
        "predicates: the column names (default: the ontology's). Returns {triplets [m, 3] (s, p, o) best first, scores [m], implied [m], "
        "pruned [{s, p, o, predicate, score, axiom, conflict}]}");
  py::class_<Evaluator>(m, "Evaluator", "R@K, mR@K and zR@K (OG-SGG §4.4), both per-image means and dataset-global, as ogsgg evaluate")
      .def(py::init<const py::object&, std::vector<int>, const std::vector<py::object>&, const std::string&, const py::object&,
                    std::optional<std::vector<std::string>>, std::optional<std::vector<std::string>>,
                    const std::optional<std::vector<std::vector<std::string>>>&, const std::string&, const std::string&>(),
           py::arg("predicates"), py::arg("K") = std::vector<int>{20, 50, 100},
           py::arg("k") = std::vector<py::object>{py::int_(1), py::str("P")}, py::arg("divisor") = "min", py::arg("ontology") = py::none(),
           py::arg("classes") = py::none(), py::arg("levels") = py::none(), py::arg("train") = py::none(), py::arg("implied") = "free",
           py::arg("semantics") = "restrictions")
      .def("add", [](Evaluator& e, const FloatArray& scores, const py::object& gt, const py::object& classes) { e.add(scores, gt, classes); },
           py::arg("scores"), py::arg("gt"), py::arg("classes") = py::none(),
           "One image: scores float [n(n-1), P]; gt an og-sgg image dict, or an int array [m, 3] of (s, p, o) with classes (the n class ids)")
      .def("result", [](const Evaluator& e) { return e.result(); }, "{predicates, K, k, divisor, images_evaluated, images_skipped, rows: [{post, metrics: [...]}]}")
      .def_property_readonly("images_evaluated", [](const Evaluator& e) { return e.images(); })
      .def_property_readonly("images_skipped", [](const Evaluator& e) { return e.skipped(); });
}

}  // namespace ogsgg::python
