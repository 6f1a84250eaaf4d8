#pragma once
// Annotation errors put into a clean annotation on purpose, each listed in a manifest, so that what the review
// finds can be scored against the truth (issue: the review queue; `ogsgg synth --noise`). Per triplet, one of:
//   wrong-predicate  the predicate replaced by another the ontology allows for the pair's classes (C) that the clean
//                    annotation neither states nor implies for the pair (a refused one would be a violation, found
//                    already by the reasoner), and not the predicate's inverse ((s, inverse of p, o) states (o, p, s):
//                    a reversal, not another predicate);
//   reversed         subject and object swapped, only where C allows the swapped triplet, the predicate is not
//                    symmetric and the clean annotation does not state or imply it;
//   missing          dropped;
// and per object, with the duplicate rate, a second box of its class a pixel or two off (IoU > 0.9), no triplets.
// Kinds exclude each other per triplet; a triplet drawn for a kind it cannot take stays as it was, so the rates are
// upper bounds and the manifest says what was done. Deterministic for (dataset, rates, seed).

#include <string>
#include <vector>

#include "core/ontology/ontology.h"
#include "core/scene/dataset.h"
#include "core/util/result.h"

namespace ogsgg {

struct NoiseRates {
  double wrong = 0, reversed = 0, missing = 0, duplicate = 0;
};
/** "wrong=0.05,reversed=0.03,missing=0.2,duplicate=0.01" (any subset; each in [0, 1], the triplet rates summing to at
 *  most 1). */
Result<NoiseRates> parseNoiseRates(const std::string& spec);
/** Each rate in [0, 1] and the triplet rates summing to at most 1 (what parseNoiseRates checks; for rates given as numbers). */
Status checkNoiseRates(const NoiseRates& rates);

struct InjectedError {
  enum class Kind { WrongPredicate, Reversed, Missing, DuplicateBox };
  Kind kind = Kind::WrongPredicate;
  std::string image;
  /** As annotated now (noisy): WrongPredicate (s, wrong p, o); Reversed (o, p, s) of the truth (s, p, o); Missing: none. */
  Triplet annotated{-1, -1, -1};
  Triplet truth{-1, -1, -1};  // the clean triplet (DuplicateBox: none)
  int object = -1, of = -1;   // DuplicateBox: the added object, and the one it copies
};
const char* injectedKindName(InjectedError::Kind kind);

struct NoiseManifest {
  unsigned seed = 0;
  NoiseRates rates;
  std::vector<InjectedError> errors;
  size_t count(InjectedError::Kind kind) const;
};

/** Puts the errors into `dataset` (its vocabularies unchanged; duplicates appended after an image's objects). */
NoiseManifest injectNoise(Dataset& dataset, const Ontology& ontology, const NoiseRates& rates, unsigned seed, Semantics semantics = Semantics::Restrictions);

/** Not an error: each triplet with probability `rate` written the other way round, (o, inverse of p, s) or for a
    symmetric p (o, p, s), where the ontology has that form — how a second annotator may say the same facts. Returns
    how many were restated; deterministic for (dataset, rate, seed). */
size_t restateTriplets(Dataset& dataset, const Ontology& ontology, double rate, unsigned seed, Semantics semantics = Semantics::Restrictions);

/** {"seed", "rates": {...}, "errors": [{"image", "kind", "s", "p", "o", "truth": [s, p, o]} | {"image", "kind":
 *  "duplicate-box", "object", "of"}]}, predicates by name. */
std::string manifestJson(const NoiseManifest& manifest, const Dataset& dataset);
/** Read back against the noisy dataset's vocabularies; an unknown image, predicate or index is an error naming the entry. */
Result<NoiseManifest> readManifest(const std::string& path, const Dataset& dataset);
Result<NoiseManifest> parseManifest(const std::string& text, const std::string& name, const Dataset& dataset);

}  // namespace ogsgg
