#pragma once
// Findings a reviewer dismissed ("looked at, not an error"), kept beside the dataset so that they stay dismissed when
// the dataset is opened again, the model retrained or the review run from the command line (`ogsgg review
// --dismissed`). A finding is known by what it says, never by its score or wording: its image id, kind, objects, the
// triplet it is about (by predicate name) and, for a violation, the axiom.
//
//   {"format": "ogsgg-dismissed-findings", "version": 1,
//    "dismissed": [{"image": "12", "kind": "wrong-predicate", "objects": [0, 1], "triplet": [0, "on", 1]},
//                  {"image": "3", "kind": "violation", "objects": [2, 0], "triplet": [2, "holding", 0], "axiom": "domain of holding"}]}
// (a violation's "axiom" is the evidence before its first ": "; without it, every violation of the triplet is meant).

#include <set>
#include <string>

#include "core/curate/review.h"
#include "core/util/result.h"

namespace ogsgg {

class DismissedFindings {
 public:
  /** DATASET.dismissed.json: where the studio keeps a dataset's dismissals. */
  static std::string besideDataset(const std::string& datasetPath) { return datasetPath + ".dismissed.json"; }
  static Result<DismissedFindings> read(const std::string& path);
  /** Refused, naming the file and the entry: not JSON, another format or a newer version, an entry without an image
      id or a known kind, objects or a triplet of the wrong shape. */
  static Result<DismissedFindings> parse(const std::string& text, const std::string& path);
  std::string json() const;
  Status write(const std::string& path) const;  // atomic

  /** The finding's identity (a compact JSON array), the same for the same error on any run. */
  static std::string key(const Finding& f, const Dataset& reviewed);
  /** Also true for a violation dismissed without its axiom (an entry written by hand): any violation of that triplet. */
  bool contains(const Finding& f, const Dataset& reviewed) const;
  void insert(const Finding& f, const Dataset& reviewed) { m_keys.insert(key(f, reviewed)); }
  size_t size() const { return m_keys.size(); }
  bool empty() const { return m_keys.empty(); }
  void clear() { m_keys.clear(); }
  /** The report without the dismissed findings; image scores and counts made again from what is left. */
  ReviewReport without(const ReviewReport& report, const Dataset& reviewed, size_t* dropped = nullptr) const;

 private:
  /** The key, with the violation's axiom or (written by hand) without it. */
  static std::string keyOf(const Finding& f, const Dataset& reviewed, bool withAxiom);
  std::set<std::string> m_keys;
};

}  // namespace ogsgg
