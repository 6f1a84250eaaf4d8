#pragma once
// What `ogsgg ontology info` prints: the human report of an ontology
// (the tensor's exports are in constraint_export.h). Core functions, so tests call them directly.

#include <string>

#include "core/ontology/constraint_tensor.h"
#include "core/ontology/ontology.h"
#include "core/util/result.h"

namespace ogsgg {

/** Class tree, predicate table (characteristics, inverse, domain, range) and the notes. */
std::string ontologyInfoText(const Ontology& ontology);

/** Characteristics as text: "functional, inverse functional" or "-". */
std::string characteristicsText(const ObjectProperty& property);

}  // namespace ogsgg
