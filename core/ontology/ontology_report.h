#pragma once
// What `ogsgg ontology info` and `constraints` print and write: the human report of an
// ontology and the exports of its constraint tensor. Core functions, so tests call them directly.

#include <string>

#include "core/ontology/constraint_tensor.h"
#include "core/ontology/ontology.h"
#include "core/util/result.h"

namespace ogsgg {

/** Class tree, predicate table (characteristics, inverse, domain, range) and the notes. */
std::string ontologyInfoText(const Ontology& ontology);

/** Characteristics as text: "functional, inverse functional" or "-". */
std::string characteristicsText(const ObjectProperty& property);

/** {"classes":[labels], "predicates":[labels], "allowed":[[s, p, o], ...]} with every true cell. */
std::string constraintsJson(const Ontology& ontology, const ConstraintTensor& tensor);

/** Writes the tensor by extension: .json, .npy, or .npy.xz (a [classes, classes, predicates] bool array). */
Status writeConstraints(const Ontology& ontology, const ConstraintTensor& tensor, const std::string& path);

}  // namespace ogsgg
