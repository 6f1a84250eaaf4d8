// bench_generate_ontology OUT.ttl [CLASSES DEPTH PREDICATES SEED [RESTRICTIONS]]: writes the benchmarks'
// generated ontology (default 2,000 classes, depth 6, 50 predicates, seed 7, no class restrictions, as
// bench_ontology uses) for the whole-process benchmark (scripts/bench-cli.sh).

#include <cstdio>
#include <cstdlib>
#include <string>

#include "core/util/atomic_file.h"
#include "tests/bench/generated_ontology.h"

int main(int argc, char** argv) {
  // An option where the output goes (--help) is no file name: it would have been written as one.
  if ((argc != 2 && argc != 6 && argc != 7) || argv[1][0] == '-') {
    std::fprintf(stderr, "usage: bench_generate_ontology OUT.ttl [CLASSES DEPTH PREDICATES SEED [RESTRICTIONS]]\n");
    return 1;
  }
  const bool sized = argc >= 6;
  const int classes = sized ? std::atoi(argv[2]) : 2000, depth = sized ? std::atoi(argv[3]) : 6, predicates = sized ? std::atoi(argv[4]) : 50;
  const unsigned seed = sized ? static_cast<unsigned>(std::strtoul(argv[5], nullptr, 10)) : 7u;
  const int restrictions = argc == 7 ? std::atoi(argv[6]) : 0;
  if (auto s = ogsgg::writeFileAtomic(argv[1], ogsgg::bench::generatedOntologyTurtle(classes, depth, predicates, seed, restrictions)); !s) {
    std::fprintf(stderr, "bench_generate_ontology: %s\n", s.error().what().c_str());
    return 1;
  }
  return 0;
}
