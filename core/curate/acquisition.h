#pragma once
// Which image to annotate next (DESIGN.md "Curation"): an acquisition score per image of a pool, from the model's
// scores on its boxes after the constraints level, given the set annotated so far. Per image, the `pairs` pairs the
// model finds most likely to be related (by their best allowed score) are looked at:
//   uncertainty   mean over them of 1 − (p1 − p2), the margin of the two best allowed predicates (softmax over
//                 the allowed ones);
//   entropy       mean of the softmax's entropy over the allowed predicates, over log(their number);
//   coverage      mean of 1 / (1 + n), n the annotated set's count of the pair's predicted (subject class,
//                 predicate, object class): triplets it holds rarely or never (tail predicates, zero-shot);
//   disagreement  mean of the softmax mass over all predicates that C refuses: how much the ontology prunes;
//   combined      the mean of the image's percentile ranks under uncertainty, coverage and disagreement;
//   random        a seeded shuffle (the baseline).
// Higher is "annotate sooner". Ties keep the pool's order; the same inputs give the same order on any thread count.

#include <string>
#include <vector>

#include "core/ontology/ontology.h"
#include "core/scene/dataset.h"
#include "core/scores/score_table.h"
#include "core/util/parallel.h"
#include "core/util/result.h"

namespace ogsgg {

enum class AcquisitionPolicy { Uncertainty, Entropy, Coverage, Disagreement, Combined, Random };
const char* acquisitionPolicyName(AcquisitionPolicy policy);
Result<AcquisitionPolicy> parseAcquisitionPolicy(const std::string& name);

struct AcquisitionOptions {
  AcquisitionPolicy policy = AcquisitionPolicy::Combined;
  int pairs = 20;  // the most likely pairs looked at per image
  unsigned seed = 1;  // random
  Semantics semantics = Semantics::Restrictions;
  RunOptions run;
};

struct ImageAcquisition {
  size_t image = 0;  // index into the pool
  double score = 0;  // the policy's
  double uncertainty = 0, entropy = 0, coverage = 0, disagreement = 0;
};

/** The pool's images, best first. `scores`: the model's on the pool (fitScores to the pool's predicates); an image of
 *  fewer than two boxes scores 0 (nothing to annotate between boxes). `annotated`: counted by class and predicate
 *  names. */
Result<std::vector<ImageAcquisition>> rankPool(const Dataset& pool, const ScoreSet& scores, const Dataset& annotated, const Ontology& ontology,
                                               const AcquisitionOptions& options = {});

/** `order.txt`: one image id a line; `.csv`: rank, id, score and each policy's value. Atomically. */
Status writeRanking(const std::vector<ImageAcquisition>& ranking, const Dataset& pool, const std::string& path, size_t limit = 0);

}  // namespace ogsgg
