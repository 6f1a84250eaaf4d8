#pragma once
// OG-SGG §3.3 output post-processing, on the scores of any scene graph model (DESIGN.md):
//   none         rank the scores as they are;
//   constraints  NaN where C[class(i)][class(j)][p] is false (the paper's tables);
//   axioms       constraints, then a walk of the triplets best first that culls a functional p whose
//                subject already has an accepted p, an inverse-functional p whose object has one, an
//                asymmetric p whose reverse was accepted; an accepted triplet also accepts its implied
//                inverse / symmetric triplet; by default (ImpliedTriplets::Free) it does not count towards
//                K (the paper's figures), with Count it does, with None it is not added. Under
//                Semantics::Restrictions C also holds the ∀ / ≤ 0 class restrictions, and the walk culls a
//                second object a ≤ 1 restriction allows one of.
// Every removed triplet can carry its reason and the accepted triplet it conflicts with.

#include <optional>
#include <string>
#include <vector>

#include "core/scores/score_table.h"
#include "core/ontology/constraint_tensor.h"
#include "core/ontology/ontology.h"
#include "core/scene/scene_graph.h"

namespace ogsgg {

enum class PostLevel { None, Constraints, Axioms };
const char* postLevelName(PostLevel level);
Result<PostLevel> parsePostLevel(const std::string& name);

/** What the axioms level does with the inverse / symmetric triplet an accepted one implies. */
enum class ImpliedTriplets {
  Free,   // added, matched, not counted towards K (the paper's figures)
  Count,  // added and counted towards K like any ranked triplet
  None    // not added
};
const char* impliedName(ImpliedTriplets mode);
Result<ImpliedTriplets> parseImplied(const std::string& name);

struct RankedTriplet {
  int s = -1, p = -1, o = -1;  // p: score column
  float score = 0;
  bool implied = false;        // accepted as the inverse/symmetric of a counted one; not counted towards K
};

struct PrunedTriplet {
  int s = -1, p = -1, o = -1;
  float score = 0;
  std::string axiom;                      // "domain of sitting on", "sitting on is functional", ...
  std::optional<RankedTriplet> conflict;  // the accepted triplet it conflicts with (axioms level)
};

struct PostResult {
  std::vector<RankedTriplet> ranked;  // best first; implied ones right after the triplet that implied them
  std::vector<PrunedTriplet> pruned;  // only when explaining
  bool impliedCount = false;          // implied triplets count towards K (ImpliedTriplets::Count)
  /** Whether a triplet of `ranked` takes one of the K places. */
  bool counts(const RankedTriplet& t) const { return !t.implied || impliedCount; }
  int counted() const;
};

/** How the score columns and the image's classes meet the ontology. */
struct PostBinding {
  std::vector<int> columnProperty;  // score column -> ontology property (-1: none; never pruned, no axioms)
  std::vector<int> classOf;         // dataset class id -> ontology class (-1: unknown class, never pruned by C)
  std::vector<int> columnOf;        // ontology property -> score column (-1), for implied triplets
};

class PostProcessor {
 public:
  PostProcessor(const Ontology& ontology, PostBinding binding, PostLevel level, ImpliedTriplets implied = ImpliedTriplets::Free,
                Semantics semantics = Semantics::Restrictions);

  PostLevel level() const { return m_level; }
  ImpliedTriplets implied() const { return m_implied; }
  Semantics semantics() const { return m_semantics; }
  /**
   * Ranks the image's triplets under graph constraint k (each pair's k best finite scores), keeping
   * at most `limit` counted triplets (0: all). Ties break by pair row, then column (deterministic).
   * `explain` fills out.pruned with the reason of every removal.
   */
  void run(const SceneGraph& image, const ScoreTable& scores, int k, int limit, PostResult& out, bool explain = false) const;

 private:
  std::string constraintReason(int sClass, int oClass, int column) const;

  const Ontology& m_onto;
  PostBinding m_binding;
  PostLevel m_level;
  ImpliedTriplets m_implied;
  Semantics m_semantics;
  ConstraintTensor m_tensor;           // over every ontology class
  struct AtMostOne {
    int rule;    // index into Ontology::restrictionRules()
    bool anchorIsSubject;
  };
  std::vector<std::vector<AtMostOne>> m_atMostOne;  // per column: the ≤ 1 rules its predicate reaches
  std::vector<uint8_t> m_functional, m_inverseFunctional, m_asymmetric;  // per column
  std::vector<int> m_impliedColumn;    // per column: the column of its inverse (or itself when symmetric), -1
};

}  // namespace ogsgg
