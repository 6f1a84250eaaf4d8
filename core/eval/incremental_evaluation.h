#pragma once
// One evaluation fed an image at a time: for each post-processing level and graph constraint k, the image's
// ranking (core/eval/post_processor.h) and its R@K / mR@K / zR@K (core/eval/metrics.h). evaluate() feeds it the
// test set in chunks (the CLI, the studio, the experiment); the Python Evaluator feeds it the images it is given.

#include <memory>
#include <string>
#include <vector>

#include "core/eval/evaluation.h"

namespace ogsgg {

class IncrementalEvaluation {
 public:
  /**
   * `ontology` may be null when every level is "none". Scores' columns are `predicates`; class ids index
   * `classes`. `train` (may be null): zR@K, by class and predicate names. `binding`: the vocabularies bound to
   * the ontology (null: bound here). Options are checked; ks empty: {1, P}; Ks sorted.
   */
  static Result<IncrementalEvaluation> make(std::shared_ptr<const Ontology> ontology, const Vocabulary& classes, const Vocabulary& predicates,
                                            const TrainingTriplets* train, const EvaluationOptions& options, const SceneBinding* binding = nullptr);
  /** The same evaluation with no image added yet (a chunk of images evaluated on another thread). */
  IncrementalEvaluation emptyCopy() const;

  /** Whether an image is evaluated: two or more objects and a triplet (others are counted as skipped). */
  static bool evaluates(const SceneGraph& image) { return image.objects.size() >= 2 && !image.triplets.empty(); }
  /** Class ids and triplets that do not fit the vocabularies are an error naming the image; an image that is
   *  evaluated needs a table of n(n−1) rows and P columns. */
  Status add(const SceneGraph& image, const ScoreTable& table);
  /** Counts an image that is not evaluated without looking at it (no scores needed). */
  void skip() { ++m_skipped; }
  /** Another evaluation's images after this one's (the same setup: emptyCopy()). */
  void merge(const IncrementalEvaluation& other);

  size_t images() const { return m_images; }
  size_t skipped() const { return m_skipped; }
  /** One row per level for `variant`; a report that holds rows already must have the same K, k and predicates. */
  Status appendTo(EvaluationReport& report, const std::string& variant) const;

 private:
  struct Setup;
  explicit IncrementalEvaluation(std::shared_ptr<const Setup> setup);
  std::shared_ptr<const Setup> m_setup;
  std::vector<MetricsAccumulator> m_acc;  // level-major: [level][k]
  size_t m_images = 0, m_skipped = 0;
};

}  // namespace ogsgg
