#include "core/ontology/constraint_tensor.h"

#include <fstream>
#include <set>

#include <gmock/gmock.h>
#include <nlohmann/json.hpp>
#include <gtest/gtest.h>

#include "core/ontology/constraint_export.h"
#include "core/util/npy.h"
#include "core/util/xz.h"
#include "tests/ontology/turtle_fixture.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

// n classes C0..C(n-1) and m properties P0..P(m-1); Pk has domain C(k mod n) and range C((k+1) mod n).
std::string generated(int n, int m) {
  std::string ttl;
  for (int i = 0; i < n; ++i) ttl += ":C" + std::to_string(i) + " a owl:Class .\n";
  for (int k = 0; k < m; ++k)
    ttl += ":P" + std::to_string(k) + " a owl:ObjectProperty ; rdfs:domain :C" + std::to_string(k % n) + " ; rdfs:range :C" +
           std::to_string((k + 1) % n) + " .\n";
  return ttl;
}

TEST(ConstraintTensor, PackedCellsMatchTheOntologyForManyPredicates) {
  // 70 predicates: rows straddle 64-bit words at every offset.
  auto onto = test::turtleOntology(generated(5, 70));
  ASSERT_TRUE(onto) << onto.error().what();
  const ConstraintTensor c = ConstraintTensor::build(*onto, onto->declaredClasses());
  ASSERT_EQ(c.predicateCount(), 70);
  // The tensor's two factors: per class, one 64-bit word per 64 predicates for the domain and one for the range.
  EXPECT_EQ(c.storageBytes(), 5u * 2 * 2 * sizeof(uint64_t));
  uint64_t expected = 0;
  for (int s = 0; s < c.classCount(); ++s)
    for (int o = 0; o < c.classCount(); ++o) {
      const std::vector<uint64_t> words = c.rowWords(s, o);
      for (int p = 0; p < 70; ++p) {
        const bool want = onto->satisfiesAll(c.ontologyClass(s), onto->property(p).domains) &&
                          onto->satisfiesAll(c.ontologyClass(o), onto->property(p).ranges);
        ASSERT_EQ(c.allowed(s, o, p), want) << s << "," << o << "," << p;
        ASSERT_EQ(((words[static_cast<size_t>(p) / 64] >> (p % 64)) & 1u) != 0, want);
        expected += want;
      }
    }
  EXPECT_EQ(c.countAllowed(), expected);
}

TEST(ConstraintTensor, AClassTheOntologyDoesNotKnowAllowsNothing) {
  // A dataset's class without an ontology class (index −1): no cell, with or without class restrictions; it crashed
  // building the tensor before (found by the agreement tests: a second annotator's class of another vocabulary).
  for (const char* extra : {"", ":C0 rdfs:subClassOf [ a owl:Restriction ; owl:onProperty :P0 ; owl:allValuesFrom :C1 ] .\n"}) {
    auto onto = test::turtleOntology(generated(3, 4) + extra);
    ASSERT_TRUE(onto) << onto.error().what();
    const ConstraintTensor c = ConstraintTensor::build(*onto, {0, -1, 1});
    for (int p = 0; p < 4; ++p)
      for (int k = 0; k < 3; ++k) {
        EXPECT_FALSE(c.allowed(1, k, p));
        EXPECT_FALSE(c.allowed(k, 1, p));
      }
    EXPECT_TRUE(c.allowed(0, 2, 0));  // P0: C0 → C1
  }
}

TEST(ConstraintTensor, RowHoldsEveryPredicateOfAPair) {
  auto onto = test::turtleOntology(generated(3, 7));
  ASSERT_TRUE(onto);
  const ConstraintTensor c = ConstraintTensor::build(*onto, onto->declaredClasses());
  for (int s = 0; s < 3; ++s)
    for (int o = 0; o < 3; ++o) {
      uint64_t want = 0;
      for (int p = 0; p < 7; ++p) want |= uint64_t{c.allowed(s, o, p)} << p;
      EXPECT_EQ(c.row(s, o), want);
    }
  EXPECT_NE(c.row(0, 1), 0u);
}

TEST(ConstraintTensor, ClassSelections) {
  auto onto = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  ASSERT_TRUE(onto);
  auto all = ConstraintTensor::build(*onto, ClassSelection::all());
  auto leaves = ConstraintTensor::build(*onto, ClassSelection::leaves());
  ASSERT_TRUE(all && leaves);
  EXPECT_EQ(all->classCount(), 18);
  EXPECT_EQ(leaves->classCount(), 16);
  auto named = ConstraintTensor::build(*onto, ClassSelection::byNames({"Person", "walking_frame", "cup"}));
  ASSERT_TRUE(named) << named.error().what();
  ASSERT_EQ(named->classCount(), 3);
  EXPECT_EQ(onto->cls(named->ontologyClass(1)).label, "walking frame");
  const int holding = onto->matchProperty("holding").index;
  EXPECT_TRUE(named->allowed(0, 2, holding));
  EXPECT_FALSE(named->allowed(0, 1, holding));
  auto bad = ConstraintTensor::build(*onto, ClassSelection::byNames({"person", "sofa", "lamp"}));
  ASSERT_FALSE(bad);
  EXPECT_THAT(bad.error().message, HasSubstr("\"sofa\", \"lamp\""));
}

TEST(ConstraintTensor, AmbiguousNameIsAnError) {
  auto onto = test::turtleOntology(":A a owl:Class ; rdfs:label \"seat\" . :B a owl:Class ; rdfs:label \"Seat\" .\n");
  ASSERT_TRUE(onto);
  auto t = ConstraintTensor::build(*onto, ClassSelection::byNames({"seat"}));
  ASSERT_FALSE(t);
  EXPECT_THAT(t.error().message, HasSubstr("ambiguous class names \"seat\""));
}

TEST(ConstraintTensor, NpyExportLayout) {
  auto onto = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  ASSERT_TRUE(onto);
  const ConstraintTensor c = ConstraintTensor::build(*onto, onto->declaredClasses());
  const std::vector<uint8_t> bytes = c.toBytes();
  const std::string npy = encodeNpyBool(bytes, {18, 18, 8});
  ASSERT_GE(npy.size(), 128u);
  EXPECT_EQ(npy.substr(0, 6), "\x93NUMPY");
  const size_t headerLen = static_cast<unsigned char>(npy[8]) | (static_cast<unsigned char>(npy[9]) << 8);
  EXPECT_EQ((10 + headerLen) % 64, 0u);
  EXPECT_THAT(npy.substr(10, headerLen), HasSubstr("'descr': '|b1', 'fortran_order': False, 'shape': (18, 18, 8)"));
  EXPECT_EQ(npy.size(), 10 + headerLen + 18 * 18 * 8);
  // C order: cell (s, o, p) at (s*18 + o)*8 + p.
  const int person = onto->matchClass("person").index, chair = onto->matchClass("chair").index;
  const int sittingOn = onto->matchProperty("sitting on").index;
  const size_t at = (static_cast<size_t>(person) * 18 + static_cast<size_t>(chair)) * 8 + static_cast<size_t>(sittingOn);
  EXPECT_EQ(npy[10 + headerLen + at], 1);
  const size_t reverse = (static_cast<size_t>(chair) * 18 + static_cast<size_t>(person)) * 8 + static_cast<size_t>(sittingOn);
  EXPECT_EQ(npy[10 + headerLen + reverse], 0);
}

TEST(ConstraintTensor, JsonListsEveryAllowedCell) {
  auto onto = Ontology::load(test::repoPath("ontologies/teresa.owl"));
  ASSERT_TRUE(onto);
  const ConstraintTensor c = ConstraintTensor::build(*onto, onto->declaredClasses());
  const std::string json = constraintsJson(*onto, c);
  const nlohmann::json doc = nlohmann::json::parse(json);
  ASSERT_EQ(doc["classes"].size(), 18u);
  ASSERT_EQ(doc["predicates"].size(), 8u);
  ASSERT_EQ(doc["allowed"].size(), c.countAllowed());
  std::set<std::vector<std::string>> cells;
  for (const auto& cell : doc["allowed"]) cells.insert(cell.get<std::vector<std::string>>());
  EXPECT_EQ(cells.size(), c.countAllowed());
  EXPECT_TRUE(cells.count({"person", "sitting on", "chair"}));
  EXPECT_FALSE(cells.count({"chair", "sitting on", "person"}));
  EXPECT_THAT(json, HasSubstr("\n  [\"person\", \"sitting on\", \"chair\"]"));  // one cell a line
}

TEST(ConstraintTensor, JsonOfAnEmptyTensorAndOddLabels) {
  auto onto = test::turtleOntology(
      ":A a owl:Class ; rdfs:label \"say \\\"hi\\\"\\\\\" .\n"
      ":p a owl:ObjectProperty ; rdfs:domain owl:Nothing .\n");
  ASSERT_TRUE(onto) << onto.error().what();
  const ConstraintTensor c = ConstraintTensor::build(*onto, onto->declaredClasses());
  ASSERT_EQ(c.countAllowed(), 0u);
  const nlohmann::json doc = nlohmann::json::parse(constraintsJson(*onto, c));
  EXPECT_EQ(doc["classes"][0], "say \"hi\"\\");
  EXPECT_TRUE(doc["allowed"].is_array());
  EXPECT_TRUE(doc["allowed"].empty());
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(ConstraintTensor, BytesAreEveryCellInCOrder) {
  // 7 classes x 70 predicates: rows straddle words, and the last word is partly used.
  for (const auto& [classes, predicates] : {std::pair{7, 70}, std::pair{5, 3}, std::pair{9, 64}}) {
    auto onto = test::turtleOntology(generated(classes, predicates));
    ASSERT_TRUE(onto) << onto.error().what();
    const ConstraintTensor c = ConstraintTensor::build(*onto, onto->declaredClasses());
    ASSERT_GT(c.countAllowed(), 0u);
    const std::vector<uint8_t> bytes = c.toBytes();
    ASSERT_EQ(bytes.size(), c.cellCount());
    size_t i = 0, ones = 0;
    for (int s = 0; s < c.classCount(); ++s)
      for (int o = 0; o < c.classCount(); ++o)
        for (int p = 0; p < c.predicateCount(); ++p, ++i) {
          ASSERT_EQ(bytes[i], c.allowed(s, o, p) ? 1 : 0) << classes << "x" << predicates << " cell " << s << "," << o << "," << p;
          ones += bytes[i];
        }
    EXPECT_EQ(ones, c.countAllowed());
  }
}

TEST(ConstraintTensor, StreamedFilesMatchTheTensor) {
  // 70 predicates, so packed rows straddle bytes and words.
  auto onto = test::turtleOntology(generated(6, 70));
  ASSERT_TRUE(onto) << onto.error().what();
  const ConstraintTensor c = ConstraintTensor::build(*onto, onto->declaredClasses());
  const std::string dir = test::scratchDir("constraint-export");
  ASSERT_TRUE(writeConstraints(*onto, c, dir + "/c.npy"));
  EXPECT_EQ(readAll(dir + "/c.npy"), encodeNpyBool(c.toBytes(), {6, 6, 70}));
  // Its axes beside it: the labels and IRIs of both, in the array's order.
  const nlohmann::json axes = nlohmann::json::parse(readAll(dir + "/c-names.json"));
  ASSERT_EQ(axes["class_iris"].size(), 6u);
  ASSERT_EQ(axes["predicate_iris"].size(), 70u);
  EXPECT_EQ(axes["class_iris"][0], onto->cls(c.ontologyClass(0)).iri);
  EXPECT_EQ(axes["classes"][0], onto->cls(c.ontologyClass(0)).label);
  EXPECT_EQ(axes["predicate_iris"][69], onto->property(69).iri);
  EXPECT_EQ(constraintNamesPathFor("/x/c.npy.xz"), "/x/c-names.json");

  ASSERT_TRUE(writeConstraints(*onto, c, dir + "/p.npy", NpyLayout::PackedBits));
  const std::string packed = readAll(dir + "/p.npy");
  const size_t headerLen = static_cast<unsigned char>(packed[8]) | (static_cast<unsigned char>(packed[9]) << 8);
  EXPECT_THAT(packed.substr(10, headerLen), HasSubstr("'descr': '|u1', 'fortran_order': False, 'shape': (6, 6, 9)"));
  ASSERT_EQ(packed.size(), 10 + headerLen + 6 * 6 * 9);
  for (int s = 0; s < 6; ++s)
    for (int o = 0; o < 6; ++o)
      for (int p = 0; p < 70; ++p) {  // np.packbits' big-endian bit order: predicate 0 in bit 7
        const auto byte = static_cast<unsigned char>(packed[10 + headerLen + static_cast<size_t>((s * 6 + o) * 9 + p / 8)]);
        ASSERT_EQ(((byte >> (7 - p % 8)) & 1) != 0, c.allowed(s, o, p)) << s << "," << o << "," << p;
      }

  ASSERT_TRUE(writeConstraints(*onto, c, dir + "/c.npy.xz"));
  auto unpacked = decompressXz(readAll(dir + "/c.npy.xz"));
  ASSERT_TRUE(unpacked) << unpacked.error().what();
  EXPECT_EQ(*unpacked, encodeNpyBool(c.toBytes(), {6, 6, 70}));

  ASSERT_TRUE(writeConstraints(*onto, c, dir + "/c.json"));
  EXPECT_EQ(readAll(dir + "/c.json"), constraintsJson(*onto, c));
  EXPECT_EQ(nlohmann::json::parse(readAll(dir + "/c.json"))["class_iris"], axes["class_iris"]);
  auto bad = writeConstraints(*onto, c, dir + "/c.csv");
  ASSERT_FALSE(bad);
  EXPECT_THAT(bad.error().what(), HasSubstr("c.csv"));
  auto noDir = writeConstraints(*onto, c, dir + "/missing/c.npy");
  ASSERT_FALSE(noDir);
  EXPECT_THAT(noDir.error().what(), HasSubstr("missing/c.npy"));
}

// 60,000 classes: the dense tensor would be 36 GB (it was held packed, 4.5 GB, and aborted with bad_alloc
// under a 4 GB limit: issue 28); the factors take 2 × 60,000 words, and the JSON skips classes in no domain.
TEST(ConstraintTensor, SixtyThousandClassesTakeMegabytes) {
  auto onto = test::turtleOntology(generated(60000, 10));
  ASSERT_TRUE(onto) << onto.error().what();
  const ConstraintTensor c = ConstraintTensor::build(*onto, onto->declaredClasses());
  ASSERT_EQ(c.classCount(), 60000);
  EXPECT_EQ(c.cellCount(), 36'000'000'000u);
  EXPECT_EQ(c.storageBytes(), 2u * 60000 * sizeof(uint64_t));
  EXPECT_EQ(c.countAllowed(), 10u);  // Pk: C(k) -> C(k + 1), nothing else
  const std::string json = constraintsJson(*onto, c);
  const nlohmann::json doc = nlohmann::json::parse(json);
  ASSERT_EQ(doc["allowed"].size(), 10u);
  for (const auto& cell : doc["allowed"]) {
    const std::string subject = cell[0], predicate = cell[1], object = cell[2];
    const int k = std::stoi(predicate.substr(1));
    EXPECT_EQ(subject, "C" + std::to_string(k));
    EXPECT_EQ(object, "C" + std::to_string(k + 1));
  }
}

}  // namespace
}  // namespace ogsgg
