// ogsgg.Ontology (classes, predicates, axioms, report, the constraint tensor as numpy), closure()
// and violations() over og-sgg JSON scene dicts.

#include <memory>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "core/ontology/constraint_export.h"
#include "core/ontology/constraint_tensor.h"
#include "core/ontology/ontology.h"
#include "core/ontology/reasoner.h"
#include "python/src/py_common.h"

namespace ogsgg::python {

namespace {

std::shared_ptr<Ontology> loadOntology(const std::string& path, const std::string& imports, const std::vector<std::string>& importPath,
                                       bool strictImports) {
  OntologyLoadOptions options;
  if (imports == "none") options.imports = ImportMode::None;
  else if (imports != "follow") raise("imports must be \"follow\" or \"none\", got \"" + imports + "\"");
  for (const std::string& p : importPath) pathArg(p, "import_path");
  options.importPaths = importPath;
  options.strictImports = strictImports;
  Result<Ontology> loaded = [&] {
    py::gil_scoped_release unlocked;
    return Ontology::load(pathArg(path, "path"), options);
  }();
  return std::make_shared<Ontology>(unwrap(std::move(loaded)));
}

ClassSelection selectionOf(const py::object& classes) {
  if (py::isinstance<py::str>(classes)) {
    const auto name = classes.cast<std::string>();
    if (name == "all") return ClassSelection::all();
    if (name == "all-loaded") return ClassSelection::allLoaded();
    if (name == "leaves") return ClassSelection::leaves();
    raise("classes must be \"all\", \"all-loaded\", \"leaves\" or a list of class names, got \"" + name + "\"");
  }
  try {
    return ClassSelection::byNames(classes.cast<std::vector<std::string>>());
  } catch (const py::cast_error&) {
    raise("classes must be \"all\", \"all-loaded\", \"leaves\" or a list of class names");
  }
}

Semantics semanticsOf(const std::string& name) { return unwrap(parseSemantics(name)); }

ConstraintTensor tensorOf(const Ontology& onto, const py::object& classes, const std::string& semanticsName = "restrictions") {
  const ClassSelection selection = selectionOf(classes);
  const Semantics semantics = semanticsOf(semanticsName);
  py::gil_scoped_release unlocked;
  return unwrap(ConstraintTensor::build(onto, selection, semantics));
}

/** Class c's restrictions, own and inherited, with what each does. */
py::list restrictionsOf(const Ontology& onto, int c) {
  py::list out;
  for (const auto& [from, r] : onto.restrictionsOf(c)) {
    py::dict d;
    d["text"] = onto.describe(*r);
    d["kind"] = restrictionKindName(r->kind);
    d["class"] = onto.cls(from).label;
    d["inherited"] = from != c;
    d["property"] = onto.property(r->property).label;
    d["inverse"] = r->inverse;
    d["cardinality"] = r->cardinality >= 0 ? py::object(py::int_(r->cardinality)) : py::object(py::none());
    d["filler"] = r->filler >= 0 ? py::object(py::str(onto.describe(r->filler))) : py::object(py::none());
    d["use"] = restrictionUseName(*r);
    d["file"] = r->file;
    d["line"] = r->line;
    out.append(d);
  }
  return out;
}

/** The paper's boolean array [S, O, P], written straight into a numpy.empty buffer: numpy puts big arrays
 *  on huge pages, so filling 200 M cells costs ~20 ms where a calloc'd (numpy.zeros) buffer written
 *  sparsely faults 4 KiB pages for ~0.7 s on this machine. */
py::array constraintsArray(const Ontology& onto, const py::object& classes, const std::string& semantics) {
  const ConstraintTensor tensor = tensorOf(onto, classes, semantics);
  const auto n = static_cast<py::ssize_t>(tensor.classCount()), P = static_cast<py::ssize_t>(tensor.predicateCount());
  py::array out = py::module_::import("numpy").attr("empty")(py::make_tuple(n, n, P), py::dtype("bool"));
  auto* data = static_cast<uint8_t*>(out.mutable_data());
  {
    py::gil_scoped_release unlocked;
    tensor.writeBytes(data);
  }
  return out;
}

std::vector<std::string> labelsOf(const Ontology& onto, const std::vector<int>& classes) {
  std::vector<std::string> out;
  for (int c : classes) out.push_back(onto.cls(c).label);
  return out;
}

py::list axiomsOf(const Ontology& onto) {
  py::list out;
  for (const ObjectProperty& p : onto.properties()) {
    std::vector<std::string> characteristics, inverses, supers;
    for (Characteristic c : kAllCharacteristics)
      if (p.has(c)) characteristics.emplace_back(characteristicName(c));
    for (int i : p.inverses) inverses.push_back(onto.property(i).label);
    for (int i : p.superProperties) supers.push_back(onto.property(i).label);
    py::dict d;
    d["predicate"] = p.label;
    d["iri"] = p.iri;
    d["characteristics"] = characteristics;
    d["inverses"] = inverses;
    d["super_properties"] = supers;
    d["domain"] = onto.describe(p.domains);
    d["range"] = onto.describe(p.ranges);
    out.append(d);
  }
  return out;
}

py::list reportOf(const Ontology& onto) {
  py::list out;
  for (const OntologyNote& n : onto.report()) {
    py::dict d;
    d["kind"] = n.kind == OntologyNote::Kind::Unsupported ? "unsupported" : "warning";
    d["entity"] = n.entity;
    d["message"] = n.message;
    d["file"] = n.file;
    d["line"] = n.line;
    d["text"] = n.text();
    out.append(d);
  }
  return out;
}

py::object closureOf(const Ontology& onto, const py::handle& scene, const py::handle& names, bool reflexiveLoops, bool explain,
                     const std::string& semantics) {
  const Dataset d = sceneFromPython(scene, names);
  const Reasoner reasoner(onto, SceneBinding::bind(onto, d.classes, d.predicates), semanticsOf(semantics));
  std::vector<Implication> implied;
  Dataset closed{d.classes, d.predicates, {}};
  {
    py::gil_scoped_release unlocked;
    closed.images.push_back(reasoner.closure(d.images.front(), {reflexiveLoops}, explain ? &implied : nullptr));
  }
  py::object image = imagesToPython(closed)[0];
  if (!explain) return image;
  py::list rules;
  for (const Implication& i : implied) {
    py::dict r;
    r["s"] = i.triplet.s;
    r["p"] = d.predicates.name(i.triplet.p);
    r["o"] = i.triplet.o;
    r["rule"] = i.rule;
    rules.append(r);
  }
  return py::make_tuple(image, rules);
}

py::list violationsOf(const Ontology& onto, const py::handle& scene, const py::handle& names, const std::string& semantics) {
  const Dataset d = sceneFromPython(scene, names);
  const Reasoner reasoner(onto, SceneBinding::bind(onto, d.classes, d.predicates), semanticsOf(semantics));
  std::vector<Violation> found;
  {
    py::gil_scoped_release unlocked;
    found = reasoner.violations(d.images.front());
  }
  py::list out;
  for (const Violation& v : found) {
    py::list facts;
    for (const Fact& f : v.facts)
      facts.append(py::make_tuple(f.s, f.property >= 0 ? onto.property(f.property).label : std::string(), f.o, f.asserted));
    py::dict e;
    e["kind"] = violationKindName(v.kind);
    e["axiom"] = v.axiom;
    e["explanation"] = v.explanation;
    e["objects"] = v.objects;
    e["predicate"] = v.property >= 0 ? py::object(py::str(onto.property(v.property).label)) : py::object(py::none());
    e["facts"] = facts;
    out.append(e);
  }
  return out;
}

}  // namespace

void bindOntology(py::module_& m) {
  py::class_<Ontology, std::shared_ptr<Ontology>>(m, "Ontology", "An OWL 2 ontology as OG-SGG reads it (RDF/XML, Turtle, N-Triples)")
      .def(py::init(&loadOntology), py::arg("path"), py::arg("imports") = "follow", py::arg("import_path") = std::vector<std::string>{},
           py::arg("strict_imports") = false,
           "Loads the file; owl:imports are followed offline (the file's folder, import_path, $OGSGG_IMPORT_PATH) unless imports=\"none\"")
      .def("__repr__", [](const py::object& self) {
        const Ontology& o = *ontologyArg(self, "self");
        return "<ogsgg.Ontology " + (o.files().empty() ? o.iri() : o.files().front()) + ": " + std::to_string(o.classCount()) + " classes, " +
               std::to_string(o.propertyCount()) + " predicates>";
      })
      .def_property_readonly("iri", [](const py::object& self) { return ontologyArg(self, "self")->iri(); })
      .def_property_readonly("files", [](const py::object& self) { return ontologyArg(self, "self")->files(); })
      .def_property_readonly("classes", [](const py::object& self) {
        std::vector<std::string> out;
        for (const OntologyClass& c : ontologyArg(self, "self")->classes()) out.push_back(c.label);
        return out;
      }, "labels of every named class (imported ones included), in the ontology's order")
      .def_property_readonly("leaves", [](const py::object& self) {
        const auto o = ontologyArg(self, "self");
        return labelsOf(*o, o->leafClasses());
      })
      .def_property_readonly("predicates", [](const py::object& self) { return predicateLabels(*ontologyArg(self, "self")); }, "labels of the object properties, in the order of the constraint tensor's last axis")
      .def_property_readonly("axioms", [](const py::object& self) { return axiomsOf(*ontologyArg(self, "self")); }, "per predicate: characteristics, inverses, super-properties, domain and range")
      .def_property_readonly("report", [](const py::object& self) { return reportOf(*ontologyArg(self, "self")); }, "constructs the engine could not use as written, and likely mistakes")
      .def("constraints", [](const py::object& self, const py::object& classes, const std::string& semantics) {
             return constraintsArray(*ontologyArg(self, "self"), classes, semantics);
           },
           py::arg("classes") = "all", py::arg("semantics") = "restrictions",
           "The domain/range tensor C (OG-SGG §3.3) as a numpy bool array [S, O, P]: classes \"all\" (the main file's), \"all-loaded\", "
           "\"leaves\" or a list of names; semantics \"restrictions\" (∀ / ≤ 0 class restrictions clear cells) or \"paper\"; the same "
           "array as `ogsgg ontology constraints -o C.npy`")
      .def("restrictions", [](const py::object& self, const std::string& cls) {
             const Ontology& o = *ontologyArg(self, "self");
             const NameMatch m = o.matchClass(cls);
             if (!m.ok()) raise("no single class is named \"" + cls + "\"");
             return restrictionsOf(o, m.index);
           },
           py::arg("cls"),
           "The class's restrictions, own and inherited: [{text, kind, class, inherited, property, inverse, cardinality, filler, use "
           "(prunes, at most one, expected, listed), file, line}]")
      .def("chains", [](const py::object& self) {
             const Ontology& o = *ontologyArg(self, "self");
             py::list out;
             for (int p = 0; p < o.propertyCount(); ++p)
               for (size_t k = 0; k < o.property(p).chains.size(); ++k) {
                 py::list steps;
                 for (int q : o.property(p).chains[k]) steps.append(o.property(q).label);
                 out.append(py::dict(py::arg("predicate") = o.property(p).label, py::arg("steps") = steps, py::arg("text") = o.describeChain(p, k)));
               }
             return out;
           },
           "The property chains the closure uses: [{predicate, steps, text}]")
      .def("constraint_classes", [](const py::object& self, const py::object& classes) {
             const auto o = ontologyArg(self, "self");
             return labelsOf(*o, tensorOf(*o, classes).ontologyClasses());
           },
           py::arg("classes") = "all", "the class labels along the first two axes of constraints(classes)")
      .def("constraint_axes", [](const py::object& self, const py::object& classes) {
             const auto o = ontologyArg(self, "self");
             return py::module_::import("json").attr("loads")(constraintAxesJson(*o, tensorOf(*o, classes)));
           },
           py::arg("classes") = "all",
           "{classes, class_iris, predicates, predicate_iris} of constraints(classes): the axes' labels and IRIs (two classes may "
           "share a label), as the CLI writes them beside a .npy")
      .def("is_subclass", [](const py::object& self, const std::string& sub, const std::string& super) {
        const Ontology& o = *ontologyArg(self, "self");
        const NameMatch a = o.matchClass(sub), b = o.matchClass(super);
        if (!a.ok()) raise("no single class is named \"" + sub + "\"");
        if (!b.ok()) raise("no single class is named \"" + super + "\"");
        return o.isSubClassOf(a.index, b.index);
      }, py::arg("sub"), py::arg("super"));

  m.def("closure", [](const py::object& ontology, const py::handle& scene, const py::handle& names, bool loops, bool explain, const std::string& semantics) {
          return closureOf(*ontologyArg(ontology, "ontology"), scene, names, loops, explain, semantics);
        }, py::arg("ontology"), py::arg("scene"), py::arg("names"), py::arg("reflexive_loops") = false,
        py::arg("explain") = false, py::arg("semantics") = "restrictions",
        "The scene (an og-sgg JSON image dict) with every implied triplet added (OG-SGG §3.2); explain=True also returns the "
        "implications with their rules");
  m.def("violations", [](const py::object& ontology, const py::handle& scene, const py::handle& names, const std::string& semantics) {
          return violationsOf(*ontologyArg(ontology, "ontology"), scene, names, semantics);
        }, py::arg("ontology"), py::arg("scene"), py::arg("names"), py::arg("semantics") = "restrictions",
        "Every axiom violation of the scene: kind, axiom, explanation, objects, predicate, facts (s, predicate, o, asserted)");
}

}  // namespace ogsgg::python
