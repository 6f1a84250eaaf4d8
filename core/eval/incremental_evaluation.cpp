#include "core/eval/incremental_evaluation.h"

#include <algorithm>
#include <optional>

#include "core/util/text.h"

namespace ogsgg {

struct IncrementalEvaluation::Setup {
  std::shared_ptr<const Ontology> ontology;
  Vocabulary classes, predicates;
  std::optional<TrainingTriplets> train;
  std::vector<PostLevel> levels;
  std::vector<int> Ks, ks;
  RecallDivisor divisor = RecallDivisor::MinKGt;
  ImpliedTriplets implied = ImpliedTriplets::Free;
  Semantics semantics = Semantics::Restrictions;
  std::vector<std::unique_ptr<PostProcessor>> posts;  // per level
  bool readsClasses = false;  // a level other than "none", or zR@K: the images' class ids are looked at
};

Result<IncrementalEvaluation> IncrementalEvaluation::make(std::shared_ptr<const Ontology> ontology, const Vocabulary& classes, const Vocabulary& predicates,
                                                          const TrainingTriplets* train, const EvaluationOptions& options, const SceneBinding* binding) {
  if (auto s = options.check(); !s) return s.error();
  const int P = predicates.size();
  if (P < 1) return makeError("an evaluation needs at least one predicate");
  auto setup = std::make_shared<Setup>();
  setup->classes = classes;
  setup->predicates = predicates;
  if (train) setup->train = *train;
  setup->levels = options.levels;
  setup->Ks = options.Ks;
  std::sort(setup->Ks.begin(), setup->Ks.end());
  setup->ks = options.ks.empty() ? std::vector<int>{1, P} : options.ks;
  setup->ks.erase(std::unique(setup->ks.begin(), setup->ks.end()), setup->ks.end());
  setup->divisor = options.divisor;
  setup->implied = options.implied;
  setup->semantics = options.semantics;
  const bool needsOntology = std::any_of(options.levels.begin(), options.levels.end(), [](PostLevel l) { return l != PostLevel::None; });
  if (needsOntology && !ontology) return makeError("the constraints and axioms levels need an ontology");
  // Level "none" never reads the ontology: without one, an empty ontology stands in (it lives as long as the setup).
  setup->ontology = ontology ? std::move(ontology) : std::make_shared<const Ontology>();
  std::optional<SceneBinding> bound;
  if (!binding && needsOntology) binding = &bound.emplace(SceneBinding::bind(*setup->ontology, classes, predicates));
  const PostBinding pb = binding ? PostBinding{binding->predicates, binding->classes, binding->predicateOf} : PostBinding{};
  setup->readsClasses = needsOntology || train;
  for (PostLevel level : setup->levels) setup->posts.push_back(std::make_unique<PostProcessor>(*setup->ontology, pb, level, setup->implied, setup->semantics));
  return IncrementalEvaluation(std::move(setup));
}

IncrementalEvaluation::IncrementalEvaluation(std::shared_ptr<const Setup> setup) : m_setup(std::move(setup)) {
  const Setup& s = *m_setup;
  for (size_t l = 0; l < s.levels.size(); ++l)
    for (int k : s.ks) m_acc.emplace_back(s.predicates.size(), s.Ks, k, s.divisor);
}

IncrementalEvaluation IncrementalEvaluation::emptyCopy() const { return IncrementalEvaluation(m_setup); }

Status IncrementalEvaluation::add(const SceneGraph& image, const ScoreTable& table) {
  const Setup& s = *m_setup;
  const int n = static_cast<int>(image.objects.size()), P = s.predicates.size();
  for (const SceneObject& o : image.objects)
    if (s.readsClasses && (o.cls < 0 || o.cls >= s.classes.size()))
      return makeError("image " + printable(image.id, 80) + ": class id " + std::to_string(o.cls) + " is not among the " + std::to_string(s.classes.size()) +
                       " classes");
  for (const Triplet& t : image.triplets)
    if (t.s < 0 || t.s >= n || t.o < 0 || t.o >= n || t.s == t.o || t.p < 0 || t.p >= P)
      return makeError("image " + printable(image.id, 80) + ": triplet (" + std::to_string(t.s) + ", " + std::to_string(t.p) + ", " + std::to_string(t.o) +
                       ") does not fit " + std::to_string(n) + " objects and " + std::to_string(P) + " predicates");
  if (!evaluates(image)) {
    ++m_skipped;
    return okStatus();
  }
  if (table.objects() != n || table.predicates() != P)
    return makeError("image " + printable(image.id, 80) + " has no score table of " + std::to_string(n) + " objects x " + std::to_string(P) + " predicates");
  std::vector<bool> zero;
  if (s.train)
    for (const Triplet& t : image.triplets)
      zero.push_back(!s.train->contains(s.classes.name(image.objects[static_cast<size_t>(t.s)].cls), s.predicates.name(t.p),
                                        s.classes.name(image.objects[static_cast<size_t>(t.o)].cls)));
  PostResult ranked;
  size_t a = 0;
  for (size_t l = 0; l < s.levels.size(); ++l)
    for (int k : s.ks) {
      s.posts[l]->run(image, table, k, s.Ks.back(), ranked);
      m_acc[a++].add(n, image.triplets, zero, ranked);
    }
  ++m_images;
  return okStatus();
}

void IncrementalEvaluation::merge(const IncrementalEvaluation& other) {
  for (size_t a = 0; a < m_acc.size(); ++a) m_acc[a].merge(other.m_acc[a]);
  m_images += other.m_images;
  m_skipped += other.m_skipped;
}

Status IncrementalEvaluation::appendTo(EvaluationReport& report, const std::string& variant) const {
  const Setup& s = *m_setup;
  if (report.rows.empty()) {
    report.predicates = s.predicates.names();
    report.Ks = s.Ks;
    report.ks = s.ks;
    report.divisor = s.divisor;
    report.zeroShot = s.train.has_value();
  } else if (report.Ks != s.Ks || report.ks != s.ks || report.predicates != s.predicates.names()) {
    return makeError("variant " + variant + " was evaluated with other K, k or predicates than the report's first rows");
  }
  report.imagesEvaluated = m_images;
  report.imagesSkipped = m_skipped;
  size_t a = 0;
  for (PostLevel level : s.levels) {
    EvaluationRow row{variant, level, {}, s.implied};
    for (int k : s.ks) {
      for (int K : s.Ks) row.values[k][K] = m_acc[a].values(K);
      ++a;
    }
    report.rows.push_back(std::move(row));
  }
  return okStatus();
}

}  // namespace ogsgg
