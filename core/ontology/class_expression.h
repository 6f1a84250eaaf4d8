#pragma once
// Class expressions of domain and range axioms (OG-SGG §3.3: And, Or, Not and the hierarchy),
// stored in an arena owned by the Ontology and referred to by index.

#include <string>
#include <vector>

namespace ogsgg {

using ExprId = int;

struct ClassExpression {
  enum class Kind { Thing, Nothing, Named, Union, Intersection, Complement };
  Kind kind = Kind::Thing;
  int cls = -1;                 // Named: class index
  std::vector<ExprId> operands;  // Union / Intersection: any number (an empty union is Nothing); Complement: one
};

}  // namespace ogsgg
