#pragma once
// The exports of the constraint tensor (`ogsgg ontology constraints`), streamed: a 2,000-class x
// 50-predicate tensor is 200 M cells and its JSON ~1.5 GB, so nothing here builds a whole document.

#include <string>

#include "core/ontology/constraint_tensor.h"
#include "core/ontology/ontology.h"
#include "core/util/buffered_output.h"
#include "core/util/result.h"

namespace ogsgg {

/** .npy layouts: the paper's boolean array [classes, classes, predicates] ('|b1'), or the same bits
 *  packed along the predicate axis as np.packbits(C, axis=-1) writes them (uint8
 *  [classes, classes, ceil(P/8)], first predicate in the high bit; np.unpackbits(a, axis=-1,
 *  count=P).astype(bool) gives the paper's array back). */
enum class NpyLayout { Bool, PackedBits };

/** {"classes": [labels], "class_iris": [...], "predicates": [labels], "predicate_iris": [...], "allowed": [[s, p, o], ...]},
 *  one true cell a line (by label; the IRIs tell apart two classes of one label, as SOMA's and DUL's "Configuration"). */
void writeConstraintsJson(const Ontology& ontology, const ConstraintTensor& tensor, BufferedOutput& out);
/** The .npy file of the tensor in the given layout. */
void writeConstraintsNpy(const ConstraintTensor& tensor, NpyLayout layout, BufferedOutput& out);
/** The JSON document as a string (small tensors, tests). */
std::string constraintsJson(const Ontology& ontology, const ConstraintTensor& tensor);

/** The axes of the tensor: {"classes", "class_iris", "predicates", "predicate_iris"}, as the JSON form begins. */
std::string constraintAxesJson(const Ontology& ontology, const ConstraintTensor& tensor);
/** Where an array's axes are written: OUT-names.json beside OUT.npy or OUT.npy.xz. */
std::string constraintNamesPathFor(const std::string& npyPath);

/** Writes by extension, atomically: .json, .npy, or .npy.xz (the .npy compressed; its axes go to
 *  constraintNamesPathFor(path)). */
Status writeConstraints(const Ontology& ontology, const ConstraintTensor& tensor, const std::string& path,
                        NpyLayout layout = NpyLayout::Bool);

}  // namespace ogsgg
