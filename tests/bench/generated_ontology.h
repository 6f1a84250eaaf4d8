#pragma once
// A synthetic ontology for benchmarks: a class tree of a given size and depth, and predicates whose
// domains and ranges are unions, complements and intersections of random classes. Seeded.

#include <string>

namespace ogsgg::bench {

/** Turtle text. Classes are spread over `depth` levels under 4 roots. */
std::string generatedOntologyTurtle(int classes, int depth, int predicates, unsigned seed);

}  // namespace ogsgg::bench
