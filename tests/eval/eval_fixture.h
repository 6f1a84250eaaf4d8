#pragma once
// Shared by the eval tests: teresa.owl, a test vocabulary, and builders for images and score tables.

#include <memory>

#include <gtest/gtest.h>

#include "core/eval/evaluation.h"
#include "tests/support/test_paths.h"

namespace ogsgg::test {

class TeresaEval : public ::testing::Test {
 protected:
  void SetUp() override {
    auto o = Ontology::load(repoPath("ontologies/teresa.owl"));
    ASSERT_TRUE(o) << o.error().what();
    onto = std::make_unique<Ontology>(std::move(o).value());
    data.classes = Vocabulary({"person", "chair", "table", "cup", "window"});
    data.predicates = Vocabulary({"on top of", "below", "behind", "in front of", "next to", "holding", "sitting at", "sitting on"});
    binding = SceneBinding::bind(*onto, data.classes, data.predicates);
    ASSERT_TRUE(binding.problems.empty());
  }
  int cls(const std::string& n) const { return *data.classes.find(n); }
  int pred(const std::string& n) const { return *data.predicates.find(n); }
  SceneGraph image(const std::string& id, const std::vector<std::string>& classes, const std::vector<Triplet>& gt) const {
    SceneGraph g;
    g.id = id;
    g.width = 640;
    g.height = 480;
    for (const auto& c : classes) g.objects.push_back({cls(c), {0, 0, 10, 10}});
    g.triplets = gt;
    return g;
  }
  struct Score {
    int s, o;
    std::string p;
    float v;
  };
  ScoreTable scores(int n, const std::vector<Score>& entries) const {
    ScoreTable t(n, data.predicates.size());
    for (const Score& e : entries) t.at(ScoreTable::rowOf(e.s, e.o, n), pred(e.p)) = e.v;
    return t;
  }
  PostBinding postBinding() const { return {binding.predicates, binding.classes, binding.predicateOf}; }
  Triplet t(int s, const std::string& p, int o) const { return {s, pred(p), o}; }

  std::unique_ptr<Ontology> onto;
  Dataset data;
  SceneBinding binding;
};

}  // namespace ogsgg::test
