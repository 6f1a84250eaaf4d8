// Known errors put into a clean annotation (core/curate/annotation_noise.h): each listed, each what its kind says,
// and the same for the same seed.

#include <algorithm>
#include <fstream>
#include <set>
#include <tuple>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/curate/annotation_noise.h"
#include "core/eval/detection_recall.h"
#include "core/ontology/constraint_tensor.h"
#include "core/ontology/reasoner.h"
#include "core/ontology/scene_binding.h"
#include "core/scene/formats/dataset_format.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

TEST(NoiseRates, ParseAndRefuse) {
  auto r = parseNoiseRates("wrong=0.05, reversed=0.03,missing=0.2,duplicate=0.01");
  ASSERT_TRUE(r) << r.error().what();
  EXPECT_DOUBLE_EQ(r->wrong, 0.05);
  EXPECT_DOUBLE_EQ(r->reversed, 0.03);
  EXPECT_DOUBLE_EQ(r->missing, 0.2);
  EXPECT_DOUBLE_EQ(r->duplicate, 0.01);
  EXPECT_DOUBLE_EQ(parseNoiseRates("missing=0.5")->wrong, 0);
  EXPECT_THAT(parseNoiseRates("wrongg=0.1").error().what(), HasSubstr("unknown kind \"wrongg\""));
  EXPECT_THAT(parseNoiseRates("wrong=1.5").error().what(), HasSubstr("wrong=1.5 is not a rate from 0 to 1"));
  EXPECT_THAT(parseNoiseRates("wrong=x").error().what(), HasSubstr("not a rate"));
  EXPECT_THAT(parseNoiseRates("wrong").error().what(), HasSubstr("needs a rate"));
  EXPECT_THAT(parseNoiseRates("wrong=0.6,missing=0.6").error().what(), HasSubstr("more than 1"));
}

class Noise : public ::testing::Test {
 protected:
  void SetUp() override {
    auto o = Ontology::load(test::repoPath("ontologies/teresa.owl"));
    ASSERT_TRUE(o);
    onto = std::make_unique<Ontology>(std::move(o).value());
    auto d = readDataset(test::repoPath("sample_data/teresa-like/teresa-like.json"));
    ASSERT_TRUE(d);
    clean = std::move(d).value();
  }
  std::unique_ptr<Ontology> onto;
  Dataset clean;
};

TEST_F(Noise, EveryErrorIsWhatItsKindSays) {
  Dataset noisy = clean;
  const NoiseRates rates{0.2, 0.2, 0.2, 0.1};
  const NoiseManifest m = injectNoise(noisy, *onto, rates, 7);
  using K = InjectedError::Kind;
  // The sample's 530 triplets: about a fifth each (reversal and wrong only where the ontology allows one).
  EXPECT_GT(m.count(K::WrongPredicate), 60u);
  EXPECT_GT(m.count(K::Reversed), 20u);
  EXPECT_GT(m.count(K::Missing), 80u);
  EXPECT_GT(m.count(K::DuplicateBox), 10u);
  const SceneBinding binding = SceneBinding::bind(*onto, clean.classes, clean.predicates);
  const ConstraintTensor C = ConstraintTensor::build(*onto, binding.classes);
  const Reasoner reasoner(*onto, binding);
  auto allowed = [&](int cs, int co, int p) { return C.allowed(cs, co, binding.predicates[static_cast<size_t>(p)]); };
  size_t triplets = 0, noisyTriplets = 0;
  for (size_t i = 0; i < clean.images.size(); ++i) {
    const SceneGraph &a = clean.images[i], &b = noisy.images[i];
    triplets += a.triplets.size();
    noisyTriplets += b.triplets.size();
    std::set<std::tuple<int, int, int>> closure, now;
    for (const Triplet& t : reasoner.closure(a).triplets) closure.insert({t.s, t.p, t.o});
    for (const Triplet& t : b.triplets) now.insert({t.s, t.p, t.o});
    ASSERT_EQ(now.size(), b.triplets.size()) << "no triplet twice, image " << a.id;
    ASSERT_GE(b.objects.size(), a.objects.size());
    ASSERT_TRUE(std::equal(a.objects.begin(), a.objects.end(), b.objects.begin())) << "the annotated objects are kept, duplicates go after them";
    for (const InjectedError& e : m.errors) {
      if (e.image != a.id) continue;
      auto cls = [&](int k) { return b.objects[static_cast<size_t>(k)].cls; };
      switch (e.kind) {
        case K::WrongPredicate:
          EXPECT_EQ(e.annotated.s, e.truth.s);
          EXPECT_EQ(e.annotated.o, e.truth.o);
          EXPECT_NE(e.annotated.p, e.truth.p);
          EXPECT_TRUE(now.count({e.annotated.s, e.annotated.p, e.annotated.o}));
          EXPECT_FALSE(now.count({e.truth.s, e.truth.p, e.truth.o}));
          EXPECT_TRUE(allowed(cls(e.annotated.s), cls(e.annotated.o), e.annotated.p)) << "drawn among the allowed";
          EXPECT_FALSE(closure.count({e.annotated.s, e.annotated.p, e.annotated.o})) << "and not true already";
          break;
        case K::Reversed:
          EXPECT_EQ(e.annotated, (Triplet{e.truth.o, e.truth.p, e.truth.s}));
          EXPECT_TRUE(now.count({e.annotated.s, e.annotated.p, e.annotated.o}));
          EXPECT_TRUE(allowed(cls(e.annotated.s), cls(e.annotated.o), e.annotated.p));
          EXPECT_FALSE(onto->property(binding.predicates[static_cast<size_t>(e.truth.p)]).has(Characteristic::Symmetric));
          break;
        case K::Missing:
          EXPECT_FALSE(now.count({e.truth.s, e.truth.p, e.truth.o}));
          EXPECT_TRUE(std::count(a.triplets.begin(), a.triplets.end(), e.truth));
          break;
        case K::DuplicateBox:
          ASSERT_GE(e.object, static_cast<int>(a.objects.size()));
          EXPECT_EQ(cls(e.object), cls(e.of));
          EXPECT_GT(intersectionOverUnion(b.objects[static_cast<size_t>(e.object)].box, b.objects[static_cast<size_t>(e.of)].box), 0.9);
          break;
      }
    }
  }
  EXPECT_EQ(noisyTriplets, triplets - m.count(K::Missing));
  // The same seed, the same errors; another seed, others.
  Dataset again = clean, other = clean;
  EXPECT_EQ(manifestJson(injectNoise(again, *onto, rates, 7), again), manifestJson(m, noisy));
  EXPECT_NE(manifestJson(injectNoise(other, *onto, rates, 8), other), manifestJson(m, noisy));
}

TEST_F(Noise, TheManifestReadsBackAndNamesWhatIsWrong) {
  Dataset noisy = clean;
  const NoiseManifest m = injectNoise(noisy, *onto, {0.1, 0.1, 0.1, 0.05}, 3);
  const std::string dir = test::scratchDir("noise-manifest");
  std::ofstream(dir + "/m.json") << manifestJson(m, noisy);
  auto back = readManifest(dir + "/m.json", noisy);
  ASSERT_TRUE(back) << back.error().what();
  EXPECT_TRUE(manifestJson(*back, noisy) == manifestJson(m, noisy));  // (not EXPECT_EQ: its diff of two long files says nothing)
  std::ofstream(dir + "/bad.json") << R"({"errors": [{"image": "1", "kind": "missing", "truth": [0, "flying", 1]}]})";
  EXPECT_THAT(readManifest(dir + "/bad.json", noisy).error().what(), HasSubstr("bad.json (errors[0].truth[1]): is not a predicate of the dataset"));
  std::ofstream(dir + "/bad2.json") << R"({"errors": [{"image": "nope", "kind": "missing"}]})";
  EXPECT_THAT(readManifest(dir + "/bad2.json", noisy).error().what(), HasSubstr("\"nope\" is not an image of the dataset"));
  std::ofstream(dir + "/bad3.json") << R"({"errors": [{"image": "1", "kind": "duplicate-box", "object": 900, "of": 0}]})";
  EXPECT_THAT(readManifest(dir + "/bad3.json", noisy).error().what(), HasSubstr("(errors[0].object): is not an object index"));
}

}  // namespace
}  // namespace ogsgg
