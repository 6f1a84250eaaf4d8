// The paper's TERESA ontology (TeleportaOnto.owl, Protégé RDF/XML) and our own ontologies/teresa.owl.

#include <set>

#include <gtest/gtest.h>

#include "core/ontology/constraint_tensor.h"
#include "core/ontology/ontology.h"
#include "core/util/text.h"
#include "tests/ontology/turtle_fixture.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using test::classIndex;
using test::propertyIndex;

std::set<std::string> classKeys(const Ontology& o) {
  std::set<std::string> out;
  for (int c : o.declaredClasses()) out.insert(matchKey(o.cls(c).label));
  return out;
}

std::set<std::string> propertyKeys(const Ontology& o) {
  std::set<std::string> out;
  for (const ObjectProperty& p : o.properties()) out.insert(matchKey(p.label));
  return out;
}

// Every true cell as (subject, predicate, object) label keys: comparable across IRIs and orders.
std::set<std::tuple<std::string, std::string, std::string>> allowedCells(const Ontology& o) {
  const ConstraintTensor c = ConstraintTensor::build(o, o.declaredClasses());
  std::set<std::tuple<std::string, std::string, std::string>> out;
  for (int s = 0; s < c.classCount(); ++s)
    for (int t = 0; t < c.classCount(); ++t)
      for (int p = 0; p < c.predicateCount(); ++p)
        if (c.allowed(s, t, p))
          out.emplace(matchKey(o.cls(c.ontologyClass(s)).label), matchKey(o.property(p).label), matchKey(o.cls(c.ontologyClass(t)).label));
  return out;
}

class Teleporta : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string path = test::referencePath("TeleportaOnto.owl");
    if (path.empty()) GTEST_SKIP() << "../shared/reference/TeleportaOnto.owl is absent (not part of the repo)";
    auto loaded = Ontology::load(path);
    ASSERT_TRUE(loaded) << loaded.error().what();
    onto = std::make_unique<Ontology>(std::move(loaded).value());
  }
  std::unique_ptr<Ontology> onto;
};

TEST_F(Teleporta, HasItsEighteenClassesAndEightPredicates) {
  const std::set<std::string> classes{"appliance", "camera", "chair", "counter", "cup", "door",
                                      "entrance", "food", "furniture", "grabbableobject", "paper", "pen",
                                      "person", "plant", "table", "walkingframe", "whiteboard", "window"};
  EXPECT_EQ(classKeys(*onto), classes);
  const std::set<std::string> predicates{"behind", "below", "holding", "infrontof", "nextto", "ontopof", "sittingat", "sittingon"};
  EXPECT_EQ(propertyKeys(*onto), predicates);
  EXPECT_EQ(onto->cls(classIndex(*onto, "walking frame")).label, "walkingframe");
  EXPECT_EQ(onto->property(propertyIndex(*onto, "sittingOn")).label, "sitting on");
  EXPECT_TRUE(onto->report().empty()) << onto->report().front().text();
}

TEST_F(Teleporta, HierarchyAndDisjointness) {
  const int furniture = classIndex(*onto, "furniture"), grabbable = classIndex(*onto, "GrabbableObject");
  const int chair = classIndex(*onto, "chair"), cup = classIndex(*onto, "cup"), person = classIndex(*onto, "person");
  EXPECT_TRUE(onto->isSubClassOf(chair, furniture));
  EXPECT_TRUE(onto->isSubClassOf(cup, grabbable));
  EXPECT_FALSE(onto->isSubClassOf(cup, furniture));
  EXPECT_FALSE(onto->isSubClassOf(person, furniture));
  EXPECT_TRUE(onto->areDisjoint(chair, cup));        // inherited from Furniture / GrabbableObject
  EXPECT_TRUE(onto->areDisjoint(chair, classIndex(*onto, "table")));
  EXPECT_TRUE(onto->areDisjoint(person, cup));
  EXPECT_FALSE(onto->areDisjoint(chair, furniture));
  EXPECT_EQ(onto->leafClasses().size(), 16u);  // all but furniture and grabbable object
}

TEST_F(Teleporta, CharacteristicsAndInverses) {
  const ObjectProperty& holding = onto->property(propertyIndex(*onto, "holding"));
  EXPECT_TRUE(holding.has(Characteristic::Functional));
  EXPECT_TRUE(holding.has(Characteristic::InverseFunctional));
  EXPECT_FALSE(holding.has(Characteristic::Transitive));
  EXPECT_TRUE(onto->property(propertyIndex(*onto, "behind")).has(Characteristic::Transitive));
  EXPECT_TRUE(onto->property(propertyIndex(*onto, "next to")).has(Characteristic::Symmetric));
  EXPECT_TRUE(onto->property(propertyIndex(*onto, "below")).has(Characteristic::InverseFunctional));
  EXPECT_FALSE(onto->property(propertyIndex(*onto, "below")).has(Characteristic::Functional));
  const int behind = propertyIndex(*onto, "behind"), front = propertyIndex(*onto, "in front of");
  // Declared on `behind` only; holds both ways.
  EXPECT_EQ(onto->property(behind).inverses, std::vector<int>{front});
  EXPECT_EQ(onto->property(front).inverses, std::vector<int>{behind});
}

TEST_F(Teleporta, ConstraintTensorCells) {
  const ConstraintTensor c = ConstraintTensor::build(*onto, onto->declaredClasses());
  auto at = [&](const std::string& s, const std::string& p, const std::string& o) {
    const auto& cls = c.ontologyClasses();
    const int si = static_cast<int>(std::find(cls.begin(), cls.end(), classIndex(*onto, s)) - cls.begin());
    const int oi = static_cast<int>(std::find(cls.begin(), cls.end(), classIndex(*onto, o)) - cls.begin());
    return c.allowed(si, oi, propertyIndex(*onto, p));
  };
  EXPECT_TRUE(at("person", "sitting on", "chair"));
  EXPECT_TRUE(at("cup", "on top of", "table"));
  EXPECT_TRUE(at("table", "below", "cup"));
  EXPECT_TRUE(at("person", "holding", "pen"));
  EXPECT_TRUE(at("window", "next to", "person"));
  EXPECT_FALSE(at("plant", "sitting on", "food"));
  EXPECT_FALSE(at("window", "sitting at", "table"));
  EXPECT_FALSE(at("chair", "holding", "cup"));
  EXPECT_FALSE(at("person", "on top of", "table"));
  EXPECT_FALSE(at("cup", "below", "table"));
  EXPECT_EQ(c.countAllowed(), allowedCells(*onto).size());
}

TEST_F(Teleporta, OurTeresaOntologyMatchesIt) {
  auto ours = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  ASSERT_TRUE(ours) << ours.error().what();
  EXPECT_TRUE(ours->report().empty()) << ours->report().front().text();
  EXPECT_EQ(classKeys(*ours), classKeys(*onto));
  EXPECT_EQ(propertyKeys(*ours), propertyKeys(*onto));
  EXPECT_EQ(allowedCells(*ours), allowedCells(*onto));
  for (const ObjectProperty& p : onto->properties()) {
    const ObjectProperty& q = ours->property(propertyIndex(*ours, p.label));
    EXPECT_EQ(q.characteristics, p.characteristics) << p.label;
    EXPECT_EQ(q.inverses.size(), p.inverses.size()) << p.label;
  }
  for (int a : onto->declaredClasses())
    for (int b : onto->declaredClasses())
      EXPECT_EQ(ours->areDisjoint(classIndex(*ours, onto->cls(a).label), classIndex(*ours, onto->cls(b).label)), onto->areDisjoint(a, b))
          << onto->cls(a).label << " / " << onto->cls(b).label;
}

TEST(TeresaOntology, LoadsWithoutReferenceFiles) {
  auto onto = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  ASSERT_TRUE(onto) << onto.error().what();
  EXPECT_EQ(onto->declaredClasses().size(), 18u);
  EXPECT_EQ(onto->propertyCount(), 8);
  EXPECT_EQ(onto->cls(classIndex(*onto, "WalkingFrame")).label, "walking frame");
  EXPECT_EQ(onto->hierarchyPath(classIndex(*onto, "cup")), "grabbable object > cup");
}

}  // namespace
}  // namespace ogsgg

namespace ogsgg {
namespace {

// Why --semantics restrictions can be the default: on the paper's ontology (TeleportaOnto.owl) and on ours the two
// semantics give the same tensor, and nothing for the closure or the axioms level to add (no restriction, no chain).
void expectSemanticsAgree(const Ontology& onto) {
  EXPECT_TRUE(onto.restrictionRules().empty());
  for (const ObjectProperty& p : onto.properties()) EXPECT_TRUE(p.chains.empty()) << p.label;
  const ConstraintTensor paper = ConstraintTensor::build(onto, onto.declaredClasses(), Semantics::Paper);
  const ConstraintTensor restrictions = ConstraintTensor::build(onto, onto.declaredClasses(), Semantics::Restrictions);
  EXPECT_EQ(paper.toBytes(), restrictions.toBytes());
  EXPECT_EQ(paper.countAllowed(), restrictions.countAllowed());
}

TEST(TeresaOntology, BothSemanticsAgreeOnIt) {
  auto onto = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  ASSERT_TRUE(onto) << onto.error().what();
  expectSemanticsAgree(*onto);
}

TEST_F(Teleporta, BothSemanticsAgreeOnIt) { expectSemanticsAgree(*onto); }

}  // namespace
}  // namespace ogsgg
