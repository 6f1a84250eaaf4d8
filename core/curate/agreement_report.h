#pragma once
// The agreement report and the merge's conflicts as files: Markdown (for people), JSON (everything), CSV (per image,
// or one conflict a line).

#include <string>
#include <vector>

#include "core/curate/agreement.h"
#include "core/util/result.h"

namespace ogsgg {

std::string agreementMarkdown(const AgreementReport& r, size_t worstImages = 10);
std::string agreementJson(const AgreementReport& r);
std::string agreementCsv(const AgreementReport& r);  // per image
/** By the path's extension: .md, .json or .csv (an error naming the path for another one); atomic. */
Status writeAgreement(const AgreementReport& r, const std::string& path);

std::string conflictsMarkdown(const std::vector<MergeConflict>& conflicts, MergePolicy policy, size_t show = 0);  // show 0: all
std::string conflictsJson(const std::vector<MergeConflict>& conflicts, MergePolicy policy);
std::string conflictsCsv(const std::vector<MergeConflict>& conflicts);
Status writeConflicts(const std::vector<MergeConflict>& conflicts, MergePolicy policy, const std::string& path);

}  // namespace ogsgg
