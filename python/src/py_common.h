#pragma once
// What every part of the Python module shares: the ogsgg.Error exception (its message is the CLI's,
// Error::what()), Result unwrapping, and og-sgg JSON scenes to and from Python objects.

#include <exception>
#include <string>
#include <vector>
#include <utility>

#include <pybind11/pybind11.h>

#include "core/ontology/ontology.h"
#include "core/scene/dataset.h"
#include "core/util/result.h"

namespace ogsgg::python {

namespace py = pybind11;

/** Thrown to Python as ogsgg.Error (registered in module.cpp). */
class PyError : public std::exception {
 public:
  explicit PyError(std::string message) : m_message(std::move(message)) {}
  const char* what() const noexcept override { return m_message.c_str(); }

 private:
  std::string m_message;
};

[[noreturn]] inline void raise(const Error& e) { throw PyError(e.what()); }
[[noreturn]] inline void raise(const std::string& message) { throw PyError(message); }

template <typename T>
T unwrap(Result<T>&& r) {
  if (!r) raise(r.error());
  return std::move(r).value();
}
inline void check(const Status& s) {
  if (!s) raise(s.error());
}

/** An argument that must be an ogsgg.Ontology, as the core objects: a TypeError naming the argument for None, for
 *  another type and for an Ontology made by __new__ without __init__ (pybind11 would pass any of them on as a null
 *  object, and the call would crash). With `optional`, None gives nullptr. */
std::shared_ptr<const Ontology> ontologyArg(const py::handle& value, const char* name, bool optional = false);

/** A file path argument: a ValueError naming it when it holds a NUL byte (the C library would read only the part
 *  before it: "x.owl\0junk" loaded x.owl). Returns the path. */
const std::string& pathArg(const std::string& path, const char* name);

/** The labels of the ontology's object properties, in its order (the constraint tensor's last axis). */
std::vector<std::string> predicateLabels(const Ontology& onto);

/** A list of og-sgg JSON image dicts and a names dict ({"objs", "rels"[, "attrs"]}) as a Dataset, read
 *  by the same parser as the files (so the errors are the same, with `what` as the file name). */
Dataset datasetFromPython(const py::handle& images, const py::handle& names, const std::string& what);
/** One image dict and its names dict. */
Dataset sceneFromPython(const py::handle& scene, const py::handle& names);
/** The images as a list of og-sgg JSON dicts. */
py::list imagesToPython(const Dataset& dataset);
/** {"objs": [...], "attrs": [], "rels": [...]}. */
py::dict namesToPython(const Dataset& dataset);

}  // namespace ogsgg::python
