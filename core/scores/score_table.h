#pragma once
// Scores of a scene graph model for one image (DESIGN.md "Scores"): n(n−1) rows, one per ordered
// object pair in the order (0,1),(0,2),…,(1,0),(1,2),…, and P columns of raw ranking values; NaN
// means "not allowed". Files: the paper's zip of <image id>.npy (float32 n(n−1)×P), or JSON.

#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/scene/dataset.h"
#include "core/util/result.h"

namespace ogsgg {

class ScoreTable {
 public:
  ScoreTable() = default;
  ScoreTable(int objects, int predicates, float fill = std::nanf(""));

  int objects() const { return m_objects; }
  int predicates() const { return m_predicates; }
  int rows() const { return m_objects * (m_objects - 1); }
  float at(int row, int p) const { return m_scores[static_cast<size_t>(row) * static_cast<size_t>(m_predicates) + static_cast<size_t>(p)]; }
  float& at(int row, int p) { return m_scores[static_cast<size_t>(row) * static_cast<size_t>(m_predicates) + static_cast<size_t>(p)]; }
  float score(int s, int o, int p) const { return at(rowOf(s, o, m_objects), p); }
  const std::vector<float>& data() const { return m_scores; }
  std::vector<float>& data() { return m_scores; }

  /** Row of the ordered pair (s, o), s != o, among n objects. */
  static int rowOf(int s, int o, int n) { return s * (n - 1) + (o < s ? o : o - 1); }
  /** The object count n of a row count n(n−1); -1 when the count is 0 or of no such form. */
  static int objectsForRows(size_t rows);
  static std::pair<int, int> pairOf(int row, int n) {
    const int s = row / (n - 1), r = row % (n - 1);
    return {s, r < s ? r : r + 1};
  }

 private:
  int m_objects = 0, m_predicates = 0;
  std::vector<float> m_scores;
};

/** Scores for the images of a dataset, by image id. `predicates` names the columns when known. */
struct ScoreSet {
  std::vector<std::string> predicates;
  std::map<std::string, ScoreTable> images;
  /** Arrays whose row count is no n(n−1): image id -> rows; checkScores() reports them against the image. */
  std::map<std::string, size_t> unshapedRows;
};

/**
 * Reads a zip of <image id>.npy (any .npy version 1-3, little-endian float32/float64, stored or deflated)
 * or the JSON form {"predicates": [...], "images": [{"id", "objects", "scores": [[...]]}]} (null = NaN).
 * A zip's tables take their object count from the row count; checkAgainst() verifies it per image.
 */
Result<ScoreSet> readScores(const std::string& path);
/** Writes the paper's zip layout (.zip) or the JSON form (.json), atomically. */
Status writeScores(const ScoreSet& scores, const std::string& path);

/** Every image of `dataset` with two or more objects must have a table of n(n−1) rows and `predicates` columns. */
Status checkScores(const ScoreSet& scores, const Dataset& dataset, int predicates, const std::string& file);

/**
 * OG-SGG §3.3 / DESIGN.md score adaptation: a table over source predicates becomes one over target
 * predicates; target score = mean of the finite scores of its mapped sources, NaN if none.
 * sourcesOf[t] lists the source columns of target t.
 */
ScoreTable adaptScores(const ScoreTable& source, const std::vector<std::vector<int>>& sourcesOf);
/** Every table of a set over `sourceCount` source predicates adapted so (a table of another column count is an
 *  error naming `file` and the image); afterwards scores.predicates = targets. */
Status adaptScores(ScoreSet& scores, const std::vector<std::vector<int>>& sourcesOf, size_t sourceCount, const std::vector<std::string>& targets,
                   const std::string& file);

/** sourcesOf for named columns put in another order: wanted[t] takes the columns of `names` with the same matching key (none: NaN). */
std::vector<std::vector<int>> columnsByName(const std::vector<std::string>& names, const std::vector<std::string>& wanted);

/** What alignScores does with a wanted predicate that no column is named for. */
enum class MissingColumn { Error, NaN };

/**
 * The one place score columns are put in a dataset's predicate order: named columns (scores.predicates)
 * are matched to `wanted` by matching key and reordered; afterwards scores.predicates == wanted. Unnamed
 * columns are taken to be in `wanted`'s order already (checkScores then checks their count). A table with
 * a column count other than the names', or (MissingColumn::Error) a wanted predicate without a column, is
 * an error naming `file`.
 */
Status alignScores(ScoreSet& scores, const std::vector<std::string>& wanted, const std::string& file, MissingColumn missing = MissingColumn::Error);
/** How scores meet a dataset (fitScores): which tables must be there. */
struct ScoreFit {
  MissingColumn missing = MissingColumn::Error;
  /** true: every image of two or more objects has a table of n(n−1) rows (an evaluation); false: the tables
   *  there are have the dataset's predicate count, and images may lack one (the studio's import). */
  bool everyImage = true;
};

/** The one way scores meet a dataset: columns put in its predicate order (alignScores), then the tables'
 *  shapes checked (checkScores); errors name `file`. Afterwards scores.predicates names the dataset's. */
Status fitScores(ScoreSet& scores, const Dataset& dataset, const std::string& file, const ScoreFit& fit = {});
/** readScores, then fitScores. */
Result<ScoreSet> readScoresFor(const std::string& path, const Dataset& dataset, const ScoreFit& fit = {});

/** One table whose columns are named `names`. */
Result<ScoreTable> alignScores(const ScoreTable& table, const std::vector<std::string>& names, const std::vector<std::string>& wanted,
                               MissingColumn missing = MissingColumn::NaN);

}  // namespace ogsgg
