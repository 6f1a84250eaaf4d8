#pragma once
// A synthetic ontology for benchmarks: a class tree of a given size and depth, and predicates whose
// domains and ranges are unions, complements and intersections of random classes. Seeded.

#include <string>

namespace ogsgg::bench {

/** Turtle text. Classes are spread over `depth` levels under 4 roots. `restrictions` classes get class
 *  restrictions (∀ over a union, ≤ 1, ∃, ≤ 0, in turn, some on [owl:inverseOf p]) and every tenth of them a
 *  predicate a two-step property chain, as the robot ontologies (SOMA, KnowRob) have them. */
std::string generatedOntologyTurtle(int classes, int depth, int predicates, unsigned seed, int restrictions = 0);

}  // namespace ogsgg::bench
