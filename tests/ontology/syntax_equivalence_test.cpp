// One ontology written in RDF/XML, Turtle and N-Triples must load to the same Ontology and C.

#include <gtest/gtest.h>

#include "core/ontology/constraint_tensor.h"
#include "core/ontology/constraint_export.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

class SyntaxEquivalence : public ::testing::TestWithParam<const char*> {};

Ontology loadKitchen(const std::string& ext) {
  auto onto = Ontology::load(test::repoPath("tests/data/ontology/kitchen." + ext));
  EXPECT_TRUE(onto) << onto.error().what();
  return std::move(onto).value();
}

TEST_P(SyntaxEquivalence, SameOntologyAndTensorAsTurtle) {
  const Ontology ttl = loadKitchen("ttl");
  const Ontology other = loadKitchen(GetParam());
  ASSERT_EQ(other.classCount(), ttl.classCount());
  ASSERT_EQ(other.propertyCount(), ttl.propertyCount());
  for (int c = 0; c < ttl.classCount(); ++c) {
    EXPECT_EQ(other.cls(c).iri, ttl.cls(c).iri);
    EXPECT_EQ(other.cls(c).label, ttl.cls(c).label);
    EXPECT_EQ(other.cls(c).parents, ttl.cls(c).parents);
    EXPECT_EQ(other.cls(c).disjoints.size(), ttl.cls(c).disjoints.size());
  }
  for (int p = 0; p < ttl.propertyCount(); ++p) {
    EXPECT_EQ(other.property(p).iri, ttl.property(p).iri);
    EXPECT_EQ(other.property(p).characteristics, ttl.property(p).characteristics);
    EXPECT_EQ(other.property(p).inverses, ttl.property(p).inverses);
    EXPECT_EQ(other.property(p).superProperties, ttl.property(p).superProperties);
    EXPECT_EQ(other.describe(other.property(p).domains), ttl.describe(ttl.property(p).domains));
    EXPECT_EQ(other.describe(other.property(p).ranges), ttl.describe(ttl.property(p).ranges));
  }
  EXPECT_EQ(constraintsJson(other, ConstraintTensor::build(other, other.declaredClasses())),
            constraintsJson(ttl, ConstraintTensor::build(ttl, ttl.declaredClasses())));
  EXPECT_TRUE(other.report().empty());
}

INSTANTIATE_TEST_SUITE_P(Formats, SyntaxEquivalence, ::testing::Values("owl", "nt"));

TEST(Kitchen, TensorFollowsTheExpressions) {
  const Ontology k = loadKitchen("ttl");
  const ConstraintTensor c = ConstraintTensor::build(k, k.declaredClasses());
  auto pos = [&](const std::string& label) {
    const auto& v = c.ontologyClasses();
    return static_cast<int>(std::find(v.begin(), v.end(), k.matchClass(label).index) - v.begin());
  };
  const int holds = k.matchProperty("holds").index, restsOn = k.matchProperty("rests on").index,
            heldBy = k.matchProperty("held by").index;
  EXPECT_TRUE(c.allowed(pos("human"), pos("knife"), holds));
  EXPECT_FALSE(c.allowed(pos("human"), pos("worktop"), holds));  // range: item and not surface
  EXPECT_FALSE(c.allowed(pos("knife"), pos("spoon"), holds));
  EXPECT_TRUE(c.allowed(pos("spoon"), pos("robot"), heldBy));    // through inverseOf
  EXPECT_TRUE(c.allowed(pos("knife"), pos("sink"), restsOn));
  EXPECT_TRUE(c.allowed(pos("robot"), pos("worktop"), restsOn));
  EXPECT_FALSE(c.allowed(pos("human"), pos("worktop"), restsOn)); // domain: utensil or robot
  EXPECT_FALSE(c.allowed(pos("knife"), pos("spoon"), restsOn));   // range: not (agent or utensil)
}

}  // namespace
}  // namespace ogsgg
