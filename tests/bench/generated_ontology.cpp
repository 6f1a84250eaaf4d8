#include "tests/bench/generated_ontology.h"

#include <algorithm>
#include <random>
#include <vector>

namespace ogsgg::bench {

std::string generatedOntologyTurtle(int classes, int depth, int predicates, unsigned seed, int restrictions) {
  std::mt19937 rng(seed);
  std::string ttl =
      "@prefix : <http://example.org/gen#> .\n@prefix owl: <http://www.w3.org/2002/07/owl#> .\n"
      "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .\n";
  // Breadth-first: each level's classes take parents from the level above, round robin.
  std::vector<std::vector<int>> levels(1);
  int made = 0;
  const int roots = 4;
  for (; made < roots && made < classes; ++made) {
    ttl += ":C" + std::to_string(made) + " a owl:Class ; rdfs:label \"class " + std::to_string(made) + "\" .\n";
    levels[0].push_back(made);
  }
  for (int level = 1; level < depth && made < classes; ++level) {
    levels.emplace_back();
    const auto& above = levels[static_cast<size_t>(level - 1)];
    const int want = level + 1 == depth ? classes - made : static_cast<int>(above.size()) * 4;
    for (int i = 0; i < want && made < classes; ++i, ++made) {
      const int parent = above[static_cast<size_t>(i) % above.size()];
      ttl += ":C" + std::to_string(made) + " a owl:Class ; rdfs:label \"class " + std::to_string(made) + "\" ; rdfs:subClassOf :C" +
             std::to_string(parent) + " .\n";
      levels.back().push_back(made);
    }
  }
  std::uniform_int_distribution<int> pick(0, made - 1);
  auto c = [&] { return ":C" + std::to_string(pick(rng)); };
  for (int p = 0; p < predicates; ++p) {
    const std::string name = ":p" + std::to_string(p);
    ttl += name + " a owl:ObjectProperty ; rdfs:label \"predicate " + std::to_string(p) + "\" ;\n";
    switch (p % 3) {
      case 0:
        ttl += "  rdfs:domain [ owl:unionOf ( " + c() + " " + c() + " " + c() + " ) ] ;\n";
        ttl += "  rdfs:range [ owl:complementOf [ owl:unionOf ( " + c() + " " + c() + " ) ] ] .\n";
        break;
      case 1:
        ttl += "  rdfs:domain [ owl:complementOf " + c() + " ] ;\n";
        ttl += "  rdfs:range [ owl:unionOf ( " + c() + " [ owl:intersectionOf ( " + c() + " [ owl:complementOf " + c() + " ] ) ] ) ] .\n";
        break;
      default:
        ttl += "  rdfs:domain " + c() + " ; rdfs:domain [ owl:unionOf ( " + c() + " " + c() + " ) ] ;\n";
        ttl += "  owl:inverseOf :p" + std::to_string(p - 1) + " .\n";
        break;
    }
  }
  std::uniform_int_distribution<int> pickP(0, std::max(predicates - 1, 0));
  for (int k = 0; k < restrictions && predicates > 0; ++k) {
    const std::string p = ":p" + std::to_string(pickP(rng));
    const std::string on = k % 5 == 4 ? "[ owl:inverseOf " + p + " ]" : p;
    std::string r;
    switch (k % 4) {
      case 0: r = "owl:allValuesFrom [ owl:unionOf ( " + c() + " " + c() + " ) ]"; break;
      case 1: r = "owl:maxCardinality \"1\"^^<http://www.w3.org/2001/XMLSchema#nonNegativeInteger>"; break;
      case 2: r = "owl:someValuesFrom " + c(); break;
      default: r = "owl:maxQualifiedCardinality \"0\"^^<http://www.w3.org/2001/XMLSchema#nonNegativeInteger> ; owl:onClass " + c(); break;
    }
    ttl += c() + " rdfs:subClassOf [ a owl:Restriction ; owl:onProperty " + on + " ; " + r + " ] .\n";
    if (k % 10 == 9) ttl += ":p" + std::to_string(pickP(rng)) + " owl:propertyChainAxiom ( :p" + std::to_string(pickP(rng)) + " :p" + std::to_string(pickP(rng)) + " ) .\n";
  }
  return ttl;
}

}  // namespace ogsgg::bench
