#pragma once
// The review queue (DESIGN.md "Curation"): likely annotation errors of a dataset, each a finding with a score in
// [0, 1], its evidence and the fix it suggests, ranked; and per image a score pooled from its findings. How each
// score is made, and why, is in docs/curation.md. Deterministic: the same inputs give the same queue, on any
// number of threads.

#include <optional>
#include <string>
#include <vector>

#include "core/ontology/ontology.h"
#include "core/scene/dataset.h"
#include "core/scores/score_table.h"
#include "core/util/parallel.h"
#include "core/util/result.h"

namespace ogsgg {

enum class FindingKind { WrongPredicate, Reversed, Violation, Missing, ExpectedMissing, DuplicateBox, BoxClass };
/** "wrong-predicate", "reversed", "violation", "missing", "expected-missing", "duplicate-box", "box-class". */
const char* findingKindName(FindingKind kind);
Result<FindingKind> parseFindingKind(const std::string& name);
inline constexpr FindingKind kAllFindingKinds[] = {FindingKind::WrongPredicate, FindingKind::Reversed,     FindingKind::Violation,
                                                   FindingKind::Missing,        FindingKind::ExpectedMissing, FindingKind::DuplicateBox,
                                                   FindingKind::BoxClass};

/** What applying a finding changes (one undo step in the studio). */
struct FindingFix {
  enum class Kind { None, SetPredicate, Reverse, AddTriplet, DeleteObject, SetClass };
  Kind kind = Kind::None;
  Triplet triplet{-1, -1, -1};  // SetPredicate / Reverse: the annotated triplet becomes this one; AddTriplet: this one is added
  int object = -1;              // DeleteObject, SetClass
  std::string className;        // SetClass: the detector's class (maybe not yet in the vocabulary)
};
const char* fixKindName(FindingFix::Kind kind);

struct Finding {
  FindingKind kind = FindingKind::Violation;
  size_t image = 0;                // index into the dataset's images
  std::vector<int> objects;        // the objects it is about (highlighted)
  std::optional<Triplet> triplet;  // the annotated triplet it is about (Missing, ExpectedMissing: the proposed one)
  double score = 0;                // in [0, 1]: how likely an error, comparable within a kind
  std::string evidence;            // one sentence for people
  FindingFix fix;
};

struct ReviewOptions {
  Semantics semantics = Semantics::Restrictions;
  /** missing: the share of the annotated triplets an unannotated triplet must score above (its finding's score). */
  double missingMinScore = 0.25;
  int missingPerImage = 20;      // missing: at most this many an image, the best (0: no limit)
  double duplicateIou = 0.9;     // duplicate-box: same class and at least this overlap
  double boxClassIou = 0.5;      // box-class: the proposal that overlaps an annotated box most, at least this much
  double boxClassMinScore = 0.5; // box-class: and at least this confident
  RunOptions run;
};

struct ImageReview {
  size_t image = 0;
  double score = 0;  // 1 − Π(1 − finding score): the chance that the image holds at least one error, if they were independent
  size_t findings = 0;
};

struct ReviewReport {
  std::vector<Finding> findings;   // best first: score, then image, kind, objects
  std::vector<ImageReview> images; // every image, best first (then by index)
  bool withModel = false;
  bool withProposals = false;
};

/**
 * `scores`: the model's tables, columns in the dataset's predicate order (fitScores), or null: only violation,
 * expected-missing (without a proposed triplet), duplicate-box and box-class. `proposals`: a detector's boxes per
 * image id (classes by name, each with its score), or null (no box-class).
 */
Result<ReviewReport> reviewDataset(const Dataset& dataset, const Ontology& ontology, const ScoreSet* scores, const Dataset* proposals,
                                   const ReviewOptions& options = {});

/** The findings of one image, best first (the studio's panel filters the report, this is for one-image refreshes). */
/** report.images made from report.findings: each image's score 1 − Π(1 − s) and count, best first. */
void poolImageScores(ReviewReport& report, size_t imageCount);
std::vector<const Finding*> findingsOf(const ReviewReport& report, size_t image);

}  // namespace ogsgg
