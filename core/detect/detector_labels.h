#pragma once
// A detector's class names (a `coco.names`-style file: one name a line) and what they become in a dataset:
// the names themselves, or ontology classes through a class map [<name>.class_map] (ontology class =
// [detector classes]), the same TOML form as the dataset class maps. A detector class the map does not
// name is "unmapped": such proposals are kept under the detector's own name or dropped.

#include <string>
#include <vector>

#include "core/pipeline/predicate_map.h"
#include "core/scene/vocabulary.h"
#include "core/util/result.h"

namespace ogsgg {

/** Names, one a line (trailing spaces and a final empty line ignored); an empty or repeated name is an error with its line. */
Result<std::vector<std::string>> readClassNames(const std::string& path);
Result<std::vector<std::string>> parseClassNames(const std::string& text, const std::string& file);

struct DetectorLabels {
  std::vector<std::string> detectorNames;
  Vocabulary classes;            // the dataset's classes: the map's targets in map order (or the detector names)
  std::vector<int> classOf;      // detector class -> dataset class, -1 unmapped

  static DetectorLabels identity(const std::vector<std::string>& detectorNames);
  /** Every detector name the map gives must be one of `detectorNames`; one listed under two classes is an error naming both lines. */
  static Result<DetectorLabels> fromMap(const NameMapTable& map, const std::vector<std::string>& detectorNames);
  /** The labels a detector's proposals get: its own names, or through table [<mapName>.class_map] of `classMapFile`
   *  when one is given (`ogsgg detect --class-map` and the studio's detector both load them so). */
  static Result<DetectorLabels> load(const std::vector<std::string>& detectorNames, const std::string& classMapFile, const std::string& mapName);
  int mappedCount() const;
  /** Whether a detector's label is one of its classes. */
  bool known(int detectorClass) const { return detectorClass >= 0 && detectorClass < static_cast<int>(detectorNames.size()); }
  /** The dataset class of a known detector class; -1 when the map leaves it out. */
  int classFor(int detectorClass) const { return classOf[static_cast<size_t>(detectorClass)]; }
};

}  // namespace ogsgg
