// The ogsgg Python module's native part, ogsgg._core (python/ogsgg/__init__.py re-exports it).

#include <pybind11/pybind11.h>

#include "python/src/py_common.h"

namespace ogsgg::python {
void bindOntology(py::module_& m);
void bindDatasets(py::module_& m);
void bindEvaluation(py::module_& m);
void bindCuration(py::module_& m);
}  // namespace ogsgg::python

PYBIND11_MODULE(_core, m) {
  namespace py = pybind11;
  using namespace ogsgg::python;
  m.doc() = "OG-SGG: ontology-guided scene graph generation (native core)";
  m.attr("__version__") = OGSGG_VERSION;
  py::register_exception<PyError>(m, "Error");
  bindOntology(m);
  bindDatasets(m);
  bindEvaluation(m);
  bindCuration(m);
}
