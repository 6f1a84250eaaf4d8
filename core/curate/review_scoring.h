#pragma once
// How well a review finds the errors a manifest says were put in (core/curate/annotation_noise.h): per kind, the
// average precision of its ranked findings against the manifest's errors of that kind (every error counts; one not
// found adds nothing), and for missing triplets the recall among the first 2 × (number dropped) missing findings.
// A dropped triplet that the rest of the noisy annotation still implies (its inverse stated, a transitive chain) is
// not lost, so the missing recall counts the others ("lost"); both numbers are given.

#include <string>
#include <vector>

#include "core/curate/annotation_noise.h"
#include "core/curate/review.h"

namespace ogsgg {

struct KindScore {
  std::string kind;
  size_t errors = 0;        // in the manifest (missing: the lost ones)
  size_t findings = 0;      // of the review, of this kind
  size_t matched = 0;       // errors some finding of the kind matches
  double averagePrecision = 0;
  size_t cutoff = 0;        // missing: 2 × lost
  double recallAtCutoff = 0;
};

struct ManifestScore {
  std::vector<KindScore> kinds;  // wrong-predicate, reversed, wrong-or-reversed, missing, duplicate-box
  size_t missingDropped = 0, missingLost = 0;
};

/** `dataset`: the noisy one that was reviewed. A missing finding matches a dropped triplet stated either way round. */
ManifestScore scoreAgainstManifest(const ReviewReport& report, const NoiseManifest& manifest, const Dataset& dataset, const Ontology& ontology,
                                   Semantics semantics = Semantics::Restrictions);
/** A Markdown table of it. */
std::string manifestScoreMarkdown(const ManifestScore& score);

}  // namespace ogsgg
