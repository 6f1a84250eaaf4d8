// The Manchester pizza ontology: a large real RDF/XML file with a DOCTYPE, entities and many
// constructs the constraint engine does not use.

#include <gtest/gtest.h>

#include "core/ontology/constraint_tensor.h"
#include "core/ontology/ontology.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

constexpr const char* kNs = "https://raw.githubusercontent.com/owlcs/pizza-ontology/refs/heads/master/pizza.owl#";

class Pizza : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string path = test::referencePath("pizza.owl");
    if (path.empty()) GTEST_SKIP() << "../shared/reference/pizza.owl is absent (not part of the repo)";
    auto loaded = Ontology::load(path);
    ASSERT_TRUE(loaded) << loaded.error().what();
    onto = std::make_unique<Ontology>(std::move(loaded).value());
  }
  int cls(const std::string& fragment) {
    auto c = onto->classByIri(std::string(kNs) + fragment);
    EXPECT_TRUE(c.has_value()) << fragment;
    return c.value_or(0);
  }
  int prop(const std::string& fragment) {
    auto p = onto->propertyByIri(std::string(kNs) + fragment);
    EXPECT_TRUE(p.has_value()) << fragment;
    return p.value_or(0);
  }
  std::unique_ptr<Ontology> onto;
};

TEST_F(Pizza, LoadsWithEntitiesExpanded) {
  EXPECT_EQ(onto->iri(), "https://raw.githubusercontent.com/owlcs/pizza-ontology/refs/heads/master/pizza.owl");
  EXPECT_GE(onto->declaredClasses().size(), 95u);
  EXPECT_EQ(onto->propertyCount(), 8);
  // Classes declared more than once are one class.
  int margheritas = 0;
  for (const OntologyClass& c : onto->classes()) margheritas += c.iri == std::string(kNs) + "Margherita";
  EXPECT_EQ(margheritas, 1);
}

TEST_F(Pizza, Hierarchy) {
  const int margherita = cls("Margherita"), named = cls("NamedPizza"), pizza = cls("Pizza"), food = cls("Food");
  EXPECT_NE(std::find(onto->cls(margherita).parents.begin(), onto->cls(margherita).parents.end(), named), onto->cls(margherita).parents.end());
  EXPECT_TRUE(onto->isSubClassOf(named, pizza));
  EXPECT_TRUE(onto->isSubClassOf(margherita, pizza));
  EXPECT_TRUE(onto->isSubClassOf(margherita, food));
  EXPECT_FALSE(onto->isSubClassOf(pizza, margherita));
  EXPECT_TRUE(onto->isSubClassOf(cls("MozzarellaTopping"), cls("CheeseTopping")));
  // Defined classes sit under their named conjuncts: CheeseyPizza ≡ Pizza ⊓ ∃hasTopping.CheeseTopping.
  EXPECT_TRUE(onto->isSubClassOf(cls("CheeseyPizza"), pizza));
  EXPECT_TRUE(onto->areDisjoint(cls("MozzarellaTopping"), cls("ParmesanTopping")));
  EXPECT_TRUE(onto->areDisjoint(margherita, cls("MozzarellaTopping")));  // Pizza and PizzaTopping are disjoint
  EXPECT_EQ(onto->cls(margherita).label, "Margherita");  // its only rdfs:label is Portuguese
}

TEST_F(Pizza, RestrictionsAreUsedAndTheRestReportedNotDropped) {
  int restrictions = 0, oneOf = 0;
  for (const OntologyNote& n : onto->report()) {
    if (n.kind != OntologyNote::Kind::Unsupported) continue;
    if (n.message.find("restriction") != std::string::npos) ++restrictions;
    if (n.message.find("oneOf") != std::string::npos) ++oneOf;
    EXPECT_FALSE(n.file.empty());
    EXPECT_GT(n.line, 0) << n.text();
  }
  EXPECT_GE(oneOf, 1);
  // Read: Margherita's own ∃ hasTopping (expected relations) and its closure axiom ∀ hasTopping.(Mozzarella ⊔ Tomato).
  int some = 0, all = 0;
  for (const auto& [from, r] : onto->restrictionsOf(cls("Margherita"))) {
    if (from != cls("Margherita") || r->property != prop("hasTopping")) continue;
    some += r->kind == ClassRestriction::Kind::Some;
    all += r->kind == ClassRestriction::Kind::All;
  }
  EXPECT_EQ(some, 2);
  EXPECT_EQ(all, 1);
  size_t values = 0;
  for (const RestrictionRule& rule : onto->restrictionRules()) values += rule.kind == RestrictionRule::Kind::Values;
  EXPECT_GT(values, 20u);
  EXPECT_LT(restrictions, 10) << "restrictions the engine reads are no longer reported as unsupported";
  // The closure axiom prunes: no ham on a Margherita, under the restrictions semantics only.
  const std::vector<int> classes{cls("Margherita"), cls("HamTopping"), cls("MozzarellaTopping")};
  const ConstraintTensor with = ConstraintTensor::build(*onto, classes, Semantics::Restrictions);
  const ConstraintTensor paper = ConstraintTensor::build(*onto, classes, Semantics::Paper);
  EXPECT_FALSE(with.allowed(0, 1, prop("hasTopping")));
  EXPECT_TRUE(with.allowed(0, 2, prop("hasTopping")));
  EXPECT_TRUE(paper.allowed(0, 1, prop("hasTopping")));
  EXPECT_FALSE(with.allowed(1, 0, prop("isToppingOf")));  // the same cell said backwards
}

TEST_F(Pizza, PropertyCharacteristics) {
  const ObjectProperty& hasBase = onto->property(prop("hasBase"));
  EXPECT_TRUE(hasBase.has(Characteristic::Functional));
  EXPECT_TRUE(hasBase.has(Characteristic::InverseFunctional));
  EXPECT_TRUE(onto->property(prop("hasIngredient")).has(Characteristic::Transitive));
  EXPECT_TRUE(onto->property(prop("isIngredientOf")).has(Characteristic::Transitive));
  EXPECT_TRUE(onto->property(prop("hasTopping")).has(Characteristic::InverseFunctional));
  EXPECT_TRUE(onto->property(prop("isToppingOf")).has(Characteristic::Functional));
  EXPECT_FALSE(onto->property(prop("hasCountryOfOrigin")).has(Characteristic::Functional));
  // inverseOf declared on one side only, read both ways.
  const auto& inv = onto->property(prop("hasTopping")).inverses;
  EXPECT_EQ(inv, std::vector<int>{prop("isToppingOf")});
  EXPECT_EQ(onto->property(prop("isToppingOf")).inverses, std::vector<int>{prop("hasTopping")});
  EXPECT_EQ(onto->property(prop("hasTopping")).superProperties, std::vector<int>{prop("hasIngredient")});
}

TEST_F(Pizza, DomainAndRangeThroughSubpropertyAndInverse) {
  // isToppingOf declares no domain; it gets hasTopping's range (inverse) and isIngredientOf's domain (superproperty).
  const ObjectProperty& isToppingOf = onto->property(prop("isToppingOf"));
  const int topping = cls("MozzarellaTopping"), pizza = cls("Margherita");
  EXPECT_TRUE(onto->satisfiesAll(topping, isToppingOf.domains));
  EXPECT_FALSE(onto->satisfiesAll(pizza, isToppingOf.domains));
  EXPECT_TRUE(onto->satisfiesAll(pizza, isToppingOf.ranges));
  const ConstraintTensor c = ConstraintTensor::build(*onto, {topping, pizza});
  EXPECT_TRUE(c.allowed(0, 1, prop("isToppingOf")));
  EXPECT_FALSE(c.allowed(1, 0, prop("isToppingOf")));
  EXPECT_TRUE(c.allowed(1, 0, prop("hasTopping")));
}

}  // namespace
}  // namespace ogsgg
