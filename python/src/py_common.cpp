#include "python/src/py_common.h"

#include <pybind11/stl.h>

#include "core/scene/formats/ogsgg_json.h"
#include "core/util/text.h"

namespace ogsgg::python {

namespace {

std::string dumps(const py::handle& value) {
  // Never destroyed: a py::object released after the interpreter has finalised would crash at exit.
  static const py::object* json = new py::object(py::module_::import("json").attr("dumps"));
  return (*json)(value).cast<std::string>();
}

py::object loads(const std::string& text) {
  static const py::object* json = new py::object(py::module_::import("json").attr("loads"));
  return (*json)(py::bytes(text));
}

}  // namespace

std::shared_ptr<const Ontology> ontologyArg(const py::handle& value, const char* name, bool optional) {
  if (value.is_none()) {
    if (optional) return nullptr;
    throw py::type_error(std::string(name) + ": expected an ogsgg.Ontology, got None");
  }
  const std::string type = py::str(py::type::handle_of(value).attr("__name__")).cast<std::string>();
  if (!py::isinstance<Ontology>(value)) throw py::type_error(std::string(name) + ": expected an ogsgg.Ontology, got " + type);
  std::shared_ptr<Ontology> onto;
  try {
    onto = value.cast<std::shared_ptr<Ontology>>();
  } catch (const py::cast_error&) {
  }
  if (!onto) throw py::type_error(std::string(name) + ": an ogsgg.Ontology that was never loaded (made by __new__ without __init__)");
  return onto;
}

const std::string& pathArg(const std::string& path, const char* name) {
  if (path.find('\0') != std::string::npos)
    throw py::value_error(std::string(name) + ": the path holds a NUL byte (\"" + printable(path, 80) + "\"); no file is named so");
  return path;
}

std::vector<std::string> predicateLabels(const Ontology& onto) {
  std::vector<std::string> out;
  for (const ObjectProperty& p : onto.properties()) out.push_back(p.label);
  return out;
}

Dataset datasetFromPython(const py::handle& images, const py::handle& names, const std::string& what) {
  std::string imageText, namesText;
  try {
    imageText = dumps(images);
    namesText = dumps(names);
  } catch (const py::error_already_set& e) {
    raise(what + ": not JSON-serialisable: " + e.what());
  }
  return unwrap(parseOgsggJson(imageText, namesText, what, what + " names"));
}

Dataset sceneFromPython(const py::handle& scene, const py::handle& names) {
  py::list one;
  one.append(scene);
  return datasetFromPython(one, names, "scene");
}

py::list imagesToPython(const Dataset& dataset) { return loads(writeOgsggJsonImages(dataset)); }

py::dict namesToPython(const Dataset& dataset) {
  py::dict names;
  names["objs"] = py::cast(dataset.classes.names());
  names["attrs"] = py::list();
  names["rels"] = py::cast(dataset.predicates.names());
  return names;
}

}  // namespace ogsgg::python
