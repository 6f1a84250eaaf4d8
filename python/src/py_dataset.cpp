// Datasets and score files: read_dataset / write_dataset for every format the core reads, and the
// paper's score zips as numpy arrays.

#include <memory>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/ontology/scene_binding.h"
#include "core/scene/formats/dataset_format.h"
#include "core/scores/score_table.h"
#include "python/src/py_common.h"

namespace ogsgg::python {

namespace {

DatasetSplit splitOf(const std::string& name) {
  if (name == "train") return DatasetSplit::Train;
  if (name == "test") return DatasetSplit::Test;
  if (name == "all") return DatasetSplit::All;
  raise("split must be \"train\", \"test\" or \"all\", got \"" + name + "\"");
}

py::tuple readDatasetPy(const std::string& path, const std::string& names, const std::string& split, const std::string& annotator) {
  pathArg(path, "path");
  pathArg(names, "names");
  DatasetReadOptions options;
  options.namesPath = names;
  options.split = splitOf(split);
  options.annotator = annotator;
  Result<Dataset> read = [&] {
    py::gil_scoped_release unlocked;
    return readDataset(path, options);
  }();
  const Dataset d = unwrap(std::move(read));
  return py::make_tuple(imagesToPython(d), namesToPython(d));
}

void writeDatasetPy(const std::string& path, const py::handle& images, const py::handle& names, const std::string& format,
                    const py::object& ontology) {
  pathArg(path, "path");
  Dataset d = datasetFromPython(images, names, path);
  // The vocabularies (and so a Label Studio config) offer the ontology's classes and predicates too.
  if (!ontology.is_none()) SceneBinding::addOntologyNames(ontology.cast<const Ontology&>(), d.classes, d.predicates);
  py::gil_scoped_release unlocked;
  check(writeDataset(d, path, format));
}

/** A table's scores as a float32 array [rows, P] that owns them (no copy). */
py::array tableArray(ScoreTable&& table) {
  auto* data = new std::vector<float>(std::move(table.data()));
  py::capsule owner(data, [](void* p) { delete static_cast<std::vector<float>*>(p); });
  const auto rows = static_cast<py::ssize_t>(table.rows()), P = static_cast<py::ssize_t>(table.predicates());
  return py::array_t<float>({rows, P}, {P * py::ssize_t{sizeof(float)}, py::ssize_t{sizeof(float)}}, data->data(), owner);
}

py::tuple readScoresPy(const std::string& path) {
  pathArg(path, "path");
  Result<ScoreSet> read = [&] {
    py::gil_scoped_release unlocked;
    return readScores(path);
  }();
  ScoreSet set = unwrap(std::move(read));
  py::dict tables;
  for (auto& [id, table] : set.images) tables[py::str(id)] = tableArray(std::move(table));
  if (!set.unshapedRows.empty())
    raise(path + ": image " + set.unshapedRows.begin()->first + " has " + std::to_string(set.unshapedRows.begin()->second) +
          " score rows, which is no n(n-1)");
  return py::make_tuple(tables, set.predicates);
}

void writeScoresPy(const std::string& path, const py::dict& tables, const std::vector<std::string>& predicates) {
  pathArg(path, "path");
  ScoreSet set;
  set.predicates = predicates;
  for (const auto& [key, value] : tables) {
    const auto id = py::str(key).cast<std::string>();
    if (set.images.count(id))  // {1: a, "1": b}: both are image "1"
      raise(path + ": two tables are for image \"" + id + "\" (keys " + py::repr(key).cast<std::string>() + " and an earlier one that reads the same)");
    auto a = py::array_t<float, py::array::c_style | py::array::forcecast>::ensure(value);
    if (!a || a.ndim() != 2) raise(path + ": image " + id + ": scores must be a 2-D array [n(n-1), P]");
    const auto rows = static_cast<int>(a.shape(0)), P = static_cast<int>(a.shape(1));
    const int n = rows == 0 ? 1 : ScoreTable::objectsForRows(static_cast<size_t>(rows));  // no rows: a one-object image
    if (n < 0) raise(path + ": image " + id + ": " + std::to_string(rows) + " rows is no n(n-1)");
    ScoreTable t(n, P);
    std::copy(a.data(), a.data() + a.size(), t.data().begin());
    set.images.emplace(id, std::move(t));
  }
  py::gil_scoped_release unlocked;
  check(writeScores(set, path));
}

}  // namespace

void bindDatasets(py::module_& m) {
  m.def("read_dataset", &readDatasetPy, py::arg("path"), py::arg("names") = "", py::arg("split") = "train", py::arg("annotator") = "",
        "Reads og-sgg JSON (.json, .json.xz), SGG-Benchmark COCO with relations, OpenPSG psg.json (split by test_image_ids), a Label "
        "Studio export (annotator: whose, when it holds several), a TERESA folder, VG-SGG (.h5 with its dicts) or GQA: returns (images, names), "
        "images as og-sgg JSON dicts, names as {\"objs\", \"attrs\", \"rels\"}");
  m.def("write_dataset", &writeDatasetPy, py::arg("path"), py::arg("images"), py::arg("names"), py::arg("format") = "",
        py::arg("ontology") = py::none(),
        "Writes atomically: og-sgg JSON (and <stem>-names.json beside it) or, for a folder or format=\"teresa\", TERESA; format "
        "\"sgg-coco\", \"psg\" or \"label-studio\" (with <stem>-config.xml beside it) writes those. With an ontology, the written "
        "vocabularies list its classes and predicates too (a Label Studio config then offers them all)");
  m.def("dataset_formats", [] {
    std::vector<std::string> out;
    for (const DatasetFormat* f : datasetFormats()) out.push_back(f->name());
    return out;
  });
  m.def("read_scores", &readScoresPy, py::arg("path"),
        "A score file (the paper's zip of <image id>.npy, or JSON) as ({image id: float32 [n(n-1), P]}, column names or [])");
  m.def("write_scores", &writeScoresPy, py::arg("path"), py::arg("tables"), py::arg("predicates") = std::vector<std::string>{},
        "Writes {image id: [n(n-1), P] array} as the paper's zip (.zip) or JSON (.json), atomically");
}

}  // namespace ogsgg::python
