#pragma once
// OG-SGG §3.2: the predicate map, per ontology predicate the source predicates that mean it, read
// from TOML tables [<name>.predicate_map] as the paper's config.toml has them; and the optional
// class map [<name>.class_map] (ontology class = [source classes]) that lets triplets be checked
// against the ontology's domains and ranges.

#include <string>
#include <vector>

#include "core/ontology/constraint_tensor.h"
#include "core/ontology/ontology.h"
#include "core/scene/vocabulary.h"
#include "core/util/result.h"

namespace ogsgg {

struct MapEntry {
  std::string target;                // ontology predicate (or class)
  std::vector<std::string> sources;  // source dataset names
  int line = 0;
};

/** One [<name>.<table>] table of a TOML file, as written. */
struct NameMapTable {
  std::string file;
  std::string table;  // "teresa.predicate_map"
  std::vector<MapEntry> entries;
};

/** Reads [<mapName>.<kind>] (kind = "predicate_map" or "class_map"); a missing table is an error listing the tables present. */
Result<NameMapTable> readNameMap(const std::string& path, const std::string& mapName, const std::string& kind);
Result<NameMapTable> parseNameMap(const std::string& text, const std::string& file, const std::string& mapName, const std::string& kind);

/** A predicate map resolved against an ontology and a source predicate vocabulary. */
struct PredicateMap {
  Vocabulary targets;                       // output predicates: the ontology labels, in map order
  std::vector<int> targetProperty;          // target id -> ontology property
  std::vector<std::vector<int>> targetsOf;  // source predicate id -> target ids (empty: unmapped)
  std::vector<std::string> warnings;        // e.g. a source predicate listed under two ontology predicates

  /** Every name is checked; all unknown ones are named in one error. */
  static Result<PredicateMap> bind(const NameMapTable& table, const Ontology& ontology, const Vocabulary& sourcePredicates);
  /** For score adaptation (adaptScores): per predicate of `predicates`, the source predicates that map to it (by matching key). */
  std::vector<std::vector<int>> sourcesOf(const Vocabulary& predicates) const;
};

/** Source classes matched to ontology classes: through a class map if given, else by label. */
struct ClassBinding {
  std::vector<int> ontologyClass;  // source class id -> ontology class, -1 if none
  std::vector<std::string> warnings;

  static ClassBinding byLabel(const Ontology& ontology, const Vocabulary& sourceClasses);
  static Result<ClassBinding> fromMap(const NameMapTable& table, const Ontology& ontology, const Vocabulary& sourceClasses);
  size_t boundCount() const;
};

}  // namespace ogsgg
