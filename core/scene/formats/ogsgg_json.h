#pragma once
// The og-sgg JSON format (DESIGN.md "Formats"): a list of images
//   {id, w, h, objs:[{v, bb:[x,y,w,h]}], rels:[{si, sv, di, dv, v:[p...]}]}
// plus a names file {objs:[...], attrs:[], rels:[...]}. Plain or .xz compressed.

#include <string>

#include "core/scene/dataset.h"
#include "core/util/result.h"

namespace ogsgg {

/** The names file beside a dataset file: "<stem>-names.json" if present, else "names.json" in the same folder. */
std::string defaultNamesPath(const std::string& datasetPath);

/** Reads a dataset and its names file. Every inconsistency is an error naming the file and the field. */
Result<Dataset> readOgsggJson(const std::string& datasetPath, const std::string& namesPath);
Result<Dataset> parseOgsggJson(const std::string& datasetText, const std::string& namesText,
                               const std::string& datasetName, const std::string& namesName);

std::string writeOgsggJsonImages(const Dataset& dataset);
std::string writeOgsggJsonNames(const Dataset& dataset);
/** Writes both files atomically; a path ending in .xz is compressed. */
Status writeOgsggJson(const Dataset& dataset, const std::string& datasetPath, const std::string& namesPath);

}  // namespace ogsgg
