// Curation (core/curate): review(), rank() and inject_noise(), returning the same documents as `ogsgg review`,
// `ogsgg rank` and `ogsgg synth --noise` write.

#include <string>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/curate/acquisition.h"
#include "core/curate/agreement.h"
#include "core/curate/agreement_report.h"
#include "core/curate/annotation_noise.h"
#include "core/curate/dismissed_findings.h"
#include "core/curate/review.h"
#include "core/curate/review_report.h"
#include "python/src/py_common.h"

namespace ogsgg::python {

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

py::object parseJson(const std::string& text) { return py::module_::import("json").attr("loads")(text); }

// {image id: float32 [n(n-1), P]}, columns in the names' predicate order, as read_scores gives them.
ScoreSet scoresOf(const py::handle& value, const Dataset& ds, const char* name) {
  if (!py::isinstance<py::dict>(value)) throw py::type_error(std::string(name) + ": expected a dict {image id: array [n(n-1), P]}");
  ScoreSet set;
  set.predicates = ds.predicates.names();
  std::map<std::string, int> objects;
  for (const SceneGraph& g : ds.images) objects[g.id] = static_cast<int>(g.objects.size());
  const int P = ds.predicates.size();
  for (auto [key, array] : py::cast<py::dict>(value)) {
    const std::string id = py::str(key);
    auto it = objects.find(id);
    if (it == objects.end()) continue;  // scores of other images: not reviewed
    const FloatArray a = FloatArray::ensure(array);
    const int n = it->second, rows = n * (n - 1);
    if (!a || a.ndim() != 2 || a.shape(0) != rows || a.shape(1) != P)
      raise(std::string(name) + "[" + id + "]: must be an array of shape (" + std::to_string(rows) + ", " + std::to_string(P) + ")");
    ScoreTable t(n, P);
    std::copy(a.data(), a.data() + a.size(), t.data().begin());
    set.images[id] = std::move(t);
  }
  return set;
}

py::object review(const py::object& ontology, const py::handle& images, const py::handle& names, const py::object& scores,
                  const py::object& proposals, const std::string& semantics, double missingMin, int missingPerImage, double duplicateIou,
                  const std::string& dismissedPath) {
  const auto onto = ontologyArg(ontology, "ontology");
  const Dataset ds = datasetFromPython(images, names, "images");
  std::optional<ScoreSet> set;
  if (!scores.is_none()) set = scoresOf(scores, ds, "scores");
  std::optional<Dataset> proposed;
  if (!proposals.is_none()) {
    const py::tuple t = py::cast<py::tuple>(proposals);
    if (t.size() != 2) throw py::type_error("proposals: expected (images, names), as read_dataset returns them");
    proposed = datasetFromPython(t[0], t[1], "proposals");
  }
  std::optional<DismissedFindings> dismissed;
  if (!dismissedPath.empty()) dismissed = unwrap(DismissedFindings::read(dismissedPath));
  ReviewOptions o;
  o.semantics = unwrap(parseSemantics(semantics));
  o.missingMinScore = missingMin;
  o.missingPerImage = missingPerImage;
  o.duplicateIou = duplicateIou;
  std::string text;
  {
    py::gil_scoped_release unlocked;
    auto report = reviewDataset(ds, *onto, set ? &*set : nullptr, proposed ? &*proposed : nullptr, o);
    if (!report) {
      py::gil_scoped_acquire locked;
      raise(report.error());
    }
    text = reviewJson(dismissed ? dismissed->without(*report, ds) : *report, ds);
  }
  return parseJson(text);
}

py::list rank(const py::object& ontology, const py::handle& pool, const py::handle& names, const py::object& scores, const py::handle& annotated,
              const py::handle& annotatedNames, const std::string& policy, int pairs, unsigned seed, const std::string& semantics) {
  const auto onto = ontologyArg(ontology, "ontology");
  const Dataset ds = datasetFromPython(pool, names, "pool");
  const Dataset done = datasetFromPython(annotated, annotatedNames, "annotated");
  const ScoreSet set = scoresOf(scores, ds, "scores");
  AcquisitionOptions o;
  o.policy = unwrap(parseAcquisitionPolicy(policy));
  o.pairs = pairs;
  o.seed = seed;
  o.semantics = unwrap(parseSemantics(semantics));
  auto ranking = unwrap(rankPool(ds, set, done, *onto, o));
  py::list out;
  for (const ImageAcquisition& a : ranking) {
    py::dict d;
    d["image"] = ds.images[a.image].id;
    d["score"] = a.score;
    d["uncertainty"] = a.uncertainty;
    d["entropy"] = a.entropy;
    d["coverage"] = a.coverage;
    d["disagreement"] = a.disagreement;
    out.append(d);
  }
  return out;
}

py::tuple injectNoisePy(const py::object& ontology, const py::handle& images, const py::handle& names, double wrong, double reversed, double missing,
                        double duplicate, unsigned seed) {
  const auto onto = ontologyArg(ontology, "ontology");
  Dataset ds = datasetFromPython(images, names, "images");
  const NoiseRates rates{wrong, reversed, missing, duplicate};
  check(checkNoiseRates(rates));  // the same checks as --noise
  const NoiseManifest m = injectNoise(ds, *onto, rates, seed);
  return py::make_tuple(imagesToPython(ds), parseJson(manifestJson(m, ds)));
}

std::vector<AnnotatorDataset> annotatorsArg(const py::handle& annotations) {
  if (!py::isinstance<py::dict>(annotations))
    throw py::type_error("annotations: expected {annotator name: (images, names)}, one entry per annotator");
  std::vector<AnnotatorDataset> out;
  for (const auto& [key, value] : py::cast<py::dict>(annotations)) {
    if (!py::isinstance<py::str>(key)) throw py::type_error("annotations: the keys are the annotators' names (strings)");
    const std::string name = py::cast<std::string>(key);
    if (!py::isinstance<py::tuple>(value) || py::cast<py::tuple>(value).size() != 2)
      throw py::type_error("annotations[\"" + name + "\"]: expected (images, names), as read_dataset returns them");
    const py::tuple t = py::cast<py::tuple>(value);
    out.push_back({name, datasetFromPython(t[0], t[1], "annotations[\"" + name + "\"]")});
  }
  return out;
}

AgreementOptions agreementOptions(double iou, bool classAware, const std::string& semantics) {
  if (!(iou >= 0 && iou <= 1)) throw py::value_error("iou: expected a number from 0 to 1");
  AgreementOptions o;
  o.iou = iou;
  o.classAware = classAware;
  o.semantics = unwrap(parseSemantics(semantics));
  return o;
}

py::object agreementPy(const py::object& ontology, const py::handle& annotations, double iou, bool classAware, const std::string& semantics) {
  const auto onto = ontologyArg(ontology, "ontology");
  const std::vector<AnnotatorDataset> all = annotatorsArg(annotations);
  const AgreementOptions o = agreementOptions(iou, classAware, semantics);
  std::string text;
  {
    py::gil_scoped_release unlocked;
    auto r = measureAgreement(all, *onto, o);
    if (!r) {
      py::gil_scoped_acquire locked;
      raise(r.error());
    }
    text = agreementJson(*r);
  }
  return parseJson(text);
}

py::tuple mergePy(const py::object& ontology, const py::handle& annotations, const std::string& policy, double iou, bool classAware,
                  const std::string& semantics) {
  const auto onto = ontologyArg(ontology, "ontology");
  const std::vector<AnnotatorDataset> all = annotatorsArg(annotations);
  const AgreementOptions o = agreementOptions(iou, classAware, semantics);
  const MergePolicy p = unwrap(parseMergePolicy(policy));
  std::optional<MergeResult> merged;
  {
    py::gil_scoped_release unlocked;
    auto r = mergeAnnotations(all, *onto, p, o);
    if (!r) {
      py::gil_scoped_acquire locked;
      raise(r.error());
    }
    merged = std::move(r).value();
  }
  return py::make_tuple(imagesToPython(merged->merged), namesToPython(merged->merged), parseJson(conflictsJson(merged->conflicts, p)));
}

}  // namespace

void bindCuration(py::module_& m) {
  m.def("review", &review, py::arg("ontology"), py::arg("images"), py::arg("names"), py::arg("scores") = py::none(), py::arg("proposals") = py::none(),
        py::arg("semantics") = "restrictions", py::arg("missing_min") = 0.25, py::arg("missing_per_image") = 20, py::arg("duplicate_iou") = 0.9,
        py::arg("dismissed") = "",
        "The review queue of likely annotation errors, as `ogsgg review -o review.json` writes it: {model, proposals, counts, images "
        "[{image, score, findings}], findings [{kind, image, objects, score, evidence, triplet?, fix}]}, best first. scores: {image id: "
        "float32 [n(n-1), P]} in names['rels'] order (None: violations, expected relations, duplicate boxes only); proposals: (images, names) "
        "of a detector; dismissed: a DATASET.dismissed.json whose findings are left out");
  m.def("rank", &rank, py::arg("ontology"), py::arg("pool"), py::arg("names"), py::arg("scores"), py::arg("annotated"), py::arg("annotated_names"),
        py::arg("policy") = "combined", py::arg("pairs") = 20, py::arg("seed") = 1, py::arg("semantics") = "restrictions",
        "Which pool images to annotate next, best first, as `ogsgg rank`: [{image, score, uncertainty, entropy, coverage, disagreement}]");
  m.def("agreement", &agreementPy, py::arg("ontology"), py::arg("annotations"), py::arg("iou") = 0.5, py::arg("class_aware") = false,
        py::arg("semantics") = "restrictions",
        "Agreement of several annotators of the same images, the document `ogsgg agree -o agreement.json` writes; annotations: "
        "{annotator: (images, names)}");
  m.def("merge", &mergePy, py::arg("ontology"), py::arg("annotations"), py::arg("policy") = "majority", py::arg("iou") = 0.5,
        py::arg("class_aware") = false, py::arg("semantics") = "restrictions",
        "Their annotations merged, as `ogsgg merge`: (images, names, {policy, conflicts}); policy majority, union or intersection");
  m.def("inject_noise", &injectNoisePy, py::arg("ontology"), py::arg("images"), py::arg("names"), py::arg("wrong") = 0.0, py::arg("reversed") = 0.0,
        py::arg("missing") = 0.0, py::arg("duplicate") = 0.0, py::arg("seed") = 1,
        "Known annotation errors, as `ogsgg synth --noise`: returns (noisy images, manifest dict)");
}

}  // namespace ogsgg::python
