#pragma once
// The review queue as files: JSON (every finding with its evidence and fix, and the image scores), CSV (one finding a
// row) and Markdown (the counts, the images to look at first, the best findings), by the output's extension.

#include <string>

#include "core/curate/review.h"

namespace ogsgg {

/** What applying a fix does, for people: "make it person 1 sitting on chair 1", "delete cup 3", ... ("" for none). */
std::string fixText(const Dataset& dataset, const SceneGraph& image, const FindingFix& fix);

std::string reviewJson(const ReviewReport& report, const Dataset& dataset);
std::string reviewCsv(const ReviewReport& report, const Dataset& dataset);
/** `limit`: the findings listed (0: all). */
std::string reviewMarkdown(const ReviewReport& report, const Dataset& dataset, size_t limit = 50);
/** .json, .csv or .md (anything else: Markdown), atomically. */
Status writeReview(const ReviewReport& report, const Dataset& dataset, const std::string& path);

}  // namespace ogsgg
