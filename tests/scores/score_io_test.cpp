// Score files: the paper's zip of <image id>.npy read back exactly; npy versions and dtypes; bad row counts.

#include "core/scores/score_table.h"

#include <cmath>
#include <limits>
#include <cstring>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <zip.h>

#include "core/util/npy.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

ScoreSet sample() {
  ScoreSet set;
  ScoreTable a(3, 4);
  for (size_t i = 0; i < a.data().size(); ++i) a.data()[i] = i % 5 == 0 ? std::nanf("") : -1.5f + 0.25f * static_cast<float>(i);
  ScoreTable b(2, 4, 0.5f);
  set.images["101"] = a;
  set.images["7"] = b;
  return set;
}

void expectSame(const ScoreSet& x, const ScoreSet& y) {
  ASSERT_EQ(x.images.size(), y.images.size());
  for (const auto& [id, t] : x.images) {
    ASSERT_TRUE(y.images.count(id)) << id;
    const ScoreTable& u = y.images.at(id);
    ASSERT_EQ(t.objects(), u.objects());
    ASSERT_EQ(t.predicates(), u.predicates());
    for (size_t i = 0; i < t.data().size(); ++i) {
      if (std::isnan(t.data()[i])) EXPECT_TRUE(std::isnan(u.data()[i]));
      else EXPECT_EQ(t.data()[i], u.data()[i]);
    }
  }
}

TEST(ScoreFiles, ZipAndJsonRoundTrip) {
  const std::string dir = test::scratchDir("scores");
  for (const char* name : {"/s.zip", "/s.json"}) {
    ASSERT_TRUE(writeScores(sample(), dir + name));
    auto back = readScores(dir + name);
    ASSERT_TRUE(back) << back.error().what();
    expectSame(sample(), *back);
  }
}

// The one way a score file meets a dataset: named columns reordered to the dataset's predicates, then every
// image's table checked (an evaluation), or only the tables there are (the studio's import, NaN for a missing
// predicate).
TEST(ScoreFiles, ReadScoresForPutsColumnsInTheDatasetsOrderAndChecksShapes) {
  const std::string dir = test::scratchDir("scores-for");
  ScoreSet named;
  named.predicates = {"near", "on"};
  ScoreTable t(2, 2);
  t.data() = {1, 2, 3, 4};  // row 0: near 1, on 2
  named.images["a"] = t;
  ASSERT_TRUE(writeScores(named, dir + "/s.json"));
  Dataset d;
  d.classes = Vocabulary({"cup", "table"});
  d.predicates = Vocabulary({"on", "near"});
  SceneGraph a;
  a.id = "a";
  a.objects = {{0, {0, 0, 1, 1}, {}}, {1, {2, 0, 1, 1}, {}}};
  d.images = {a};
  auto fitted = readScoresFor(dir + "/s.json", d);
  ASSERT_TRUE(fitted) << fitted.error().what();
  EXPECT_EQ(fitted->predicates, (std::vector<std::string>{"on", "near"}));
  EXPECT_EQ(fitted->images.at("a").at(0, 0), 2.f);
  EXPECT_EQ(fitted->images.at("a").at(0, 1), 1.f);
  // An evaluation needs every image; the import takes the tables there are.
  SceneGraph b = a;
  b.id = "b";
  d.images.push_back(b);
  auto missing = readScoresFor(dir + "/s.json", d);
  ASSERT_FALSE(missing);
  EXPECT_THAT(missing.error().what(), HasSubstr("has no scores for image b"));
  EXPECT_THAT(missing.error().what(), HasSubstr("s.json"));
  EXPECT_TRUE(readScoresFor(dir + "/s.json", d, {MissingColumn::Error, false}));
  // A predicate without a column: an error, or NaN for the import.
  d.predicates = Vocabulary({"on", "near", "under"});
  EXPECT_FALSE(readScoresFor(dir + "/s.json", d, {MissingColumn::Error, false}));
  auto withNaN = readScoresFor(dir + "/s.json", d, {MissingColumn::NaN, false});
  ASSERT_TRUE(withNaN) << withNaN.error().what();
  EXPECT_TRUE(std::isnan(withNaN->images.at("a").at(0, 2)));
  // Unnamed columns must already be the dataset's count.
  ScoreSet unnamed;
  unnamed.images["a"] = t;
  ASSERT_TRUE(writeScores(unnamed, dir + "/u.zip"));
  auto wrongCount = readScoresFor(dir + "/u.zip", d, {MissingColumn::NaN, false});
  ASSERT_FALSE(wrongCount);
  EXPECT_THAT(wrongCount.error().what(), HasSubstr("image a has 2 score columns, but the dataset has 3 predicates"));
}

// A zip as numpy's savez writes it (stored entries), with float64 arrays in npy v2 and v3 and Fortran order.
std::string npyHeaderV(int version, const std::string& header) {
  std::string h = header;
  const size_t prefix = version == 1 ? 10 : 12;
  h.append((64 - (prefix + h.size() + 1) % 64) % 64, ' ');
  h += '\n';
  std::string out("\x93NUMPY", 6);
  out += static_cast<char>(version);
  out += '\0';
  const size_t len = h.size();
  if (version == 1) {
    out += static_cast<char>(len & 0xFF);
    out += static_cast<char>(len >> 8);
  } else {
    for (int i = 0; i < 4; ++i) out += static_cast<char>((len >> (8 * i)) & 0xFF);
  }
  return out + h;
}

// A score zip saved through a symlink lands in its target (the link stays); to /dev/null it replaces nothing.
TEST(ScoreFiles, ZipThroughASymlinkOrToADevice) {
  namespace fs = std::filesystem;
  const std::string dir = test::scratchDir("scores-symlink");
  fs::create_symlink("real.zip", dir + "/link.zip");
  ASSERT_TRUE(writeScores(sample(), dir + "/link.zip"));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(dir + "/link.zip")));
  auto back = readScores(dir + "/real.zip");
  ASSERT_TRUE(back) << back.error().what();
  EXPECT_EQ(back->images.size(), sample().images.size());
  ASSERT_TRUE(writeScores(sample(), "/dev/null"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

// Issue 28: an entry whose .npy header needs fewer bytes than the entry declares is refused from its first bytes,
// before the rest is inflated (a forged entry of 1.5 GB of zeros compresses to a few MB).
// ±inf survive the JSON form (as "inf" / "-inf"; they came back as NaN, "not allowed"); NaN stays null.
TEST(ScoreFiles, InfinitiesSurviveTheJsonForm) {
  const std::string dir = test::scratchDir("scores-inf");
  ScoreSet set;
  set.predicates = {"a", "b"};
  ScoreTable t(2, 2);
  t.at(0, 0) = std::numeric_limits<float>::infinity();
  t.at(0, 1) = -std::numeric_limits<float>::infinity();
  t.at(1, 0) = std::nanf("");
  t.at(1, 1) = 0.5f;
  set.images["1"] = t;
  ASSERT_TRUE(writeScores(set, dir + "/s.json"));
  auto back = readScores(dir + "/s.json");
  ASSERT_TRUE(back) << back.error().what();
  const ScoreTable& b = back->images.at("1");
  EXPECT_EQ(b.at(0, 0), std::numeric_limits<float>::infinity());
  EXPECT_EQ(b.at(0, 1), -std::numeric_limits<float>::infinity());
  EXPECT_TRUE(std::isnan(b.at(1, 0)));
  EXPECT_EQ(b.at(1, 1), 0.5f);
}

TEST(ScoreFiles, AnEntryLargerThanItsHeaderSaysIsRefusedEarly) {
  const std::string dir = test::scratchDir("scores-forged");
  std::string npy = encodeNpyFloat32(std::vector<float>(12, 0.f), {6, 2});
  npy += std::string(8 << 20, '\0');  // 8 MiB more than the shape needs
  int err = 0;
  zip_t* z = zip_open((dir + "/forged.zip").c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  ASSERT_TRUE(z);
  zip_file_add(z, "5.npy", zip_source_buffer(z, npy.data(), npy.size(), 0), 0);
  ASSERT_EQ(zip_close(z), 0);
  auto r = readScores(dir + "/forged.zip");
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error().what(), HasSubstr("declares " + std::to_string(npy.size()) + " bytes, but its .npy header needs"));
}

TEST(ScoreFiles, NpyVersionsDtypesAndFortranOrder) {
  const std::string dir = test::scratchDir("scores-npy");
  const std::string path = dir + "/savez.zip";
  int err = 0;
  zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  ASSERT_NE(z, nullptr);
  // 2 objects -> 2 rows, 3 predicates; values r*10 + c.
  std::string v2 = npyHeaderV(2, "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 3), }");
  for (int r = 0; r < 2; ++r)
    for (int c = 0; c < 3; ++c) {
      const double d = r * 10 + c;
      v2.append(reinterpret_cast<const char*>(&d), 8);
    }
  std::string v3 = npyHeaderV(3, "{'descr': '<f4', 'fortran_order': True, 'shape': (2, 3), }");
  for (int c = 0; c < 3; ++c)
    for (int r = 0; r < 2; ++r) {
      const float f = static_cast<float>(r * 10 + c);
      v3.append(reinterpret_cast<const char*>(&f), 4);
    }
  for (auto [name, bytes] : {std::pair<const char*, const std::string*>{"1.npy", &v2}, {"2.npy", &v3}}) {
    zip_source_t* src = zip_source_buffer(z, bytes->data(), bytes->size(), 0);
    const zip_int64_t idx = zip_file_add(z, name, src, ZIP_FL_OVERWRITE);
    zip_set_file_compression(z, static_cast<zip_uint64_t>(idx), ZIP_CM_STORE, 0);
  }
  ASSERT_EQ(zip_close(z), 0);
  auto set = readScores(path);
  ASSERT_TRUE(set) << set.error().what();
  for (const char* id : {"1", "2"}) {
    const ScoreTable& t = set->images.at(id);
    EXPECT_EQ(t.objects(), 2);
    EXPECT_EQ(t.predicates(), 3);
    EXPECT_EQ(t.at(1, 2), 12.0f) << id;
    EXPECT_EQ(t.at(0, 1), 1.0f) << id;
  }
}

TEST(ScoreFiles, BadNpyIsNamed) {
  auto big = decodeNpyFloat(npyHeaderV(1, "{'descr': '>f4', 'fortran_order': False, 'shape': (2, 2), }") + std::string(16, '\0'), "x.npy");
  ASSERT_FALSE(big);
  EXPECT_THAT(big.error().what(), HasSubstr("x.npy: holds dtype '>f4'"));
  auto shortData = decodeNpyFloat(npyHeaderV(1, "{'descr': '<f4', 'fortran_order': False, 'shape': (2, 2), }") + std::string(8, '\0'), "y.npy");
  ASSERT_FALSE(shortData);
  EXPECT_THAT(shortData.error().what(), HasSubstr("holds 8 data bytes, but its shape (2, 2) needs 16"));
  EXPECT_FALSE(decodeNpyFloat("not numpy", "z.npy"));
}

TEST(ScoreFiles, RowCountMustBeNTimesNMinusOne) {
  const std::string dir = test::scratchDir("scores-rows");
  ScoreSet set;
  set.images["5"] = ScoreTable(3, 2, 0.1f);  // 6 rows
  ASSERT_TRUE(writeScores(set, dir + "/s.zip"));
  auto back = readScores(dir + "/s.zip");
  ASSERT_TRUE(back);
  Dataset ds;
  ds.predicates = Vocabulary({"a", "b"});
  SceneGraph g;
  g.id = "5";
  g.objects.resize(4);
  ds.images = {g};
  auto s = checkScores(*back, ds, 2, "s.zip");
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().what(), "s.zip: image 5: 6 score rows, but its 4 objects make n(n-1) = 12 pairs");
  // A row count of no n(n-1) form (5 rows) is reported the same way.
  const std::string npy = encodeNpyFloat32(std::vector<float>(10, 0.f), {5, 2});
  int err = 0;
  zip_t* z = zip_open((dir + "/odd.zip").c_str(), ZIP_CREATE | ZIP_TRUNCATE, &err);
  zip_file_add(z, "5.npy", zip_source_buffer(z, npy.data(), npy.size(), 0), 0);
  zip_close(z);
  auto odd = readScores(dir + "/odd.zip");
  ASSERT_TRUE(odd);
  auto s2 = checkScores(*odd, ds, 2, "odd.zip");
  ASSERT_FALSE(s2);
  EXPECT_EQ(s2.error().what(), "odd.zip: image 5: 5 score rows, but its 4 objects make n(n-1) = 12 pairs");
  ds.images[0].id = "6";
  EXPECT_EQ(checkScores(*back, ds, 2, "s.zip").error().what(), "s.zip: has no scores for image 6");
}

TEST(ScoreAdaptation, MeanOfFiniteMappedScores) {
  ScoreTable src(2, 3);
  src.at(0, 0) = 1;
  src.at(0, 1) = 3;
  src.at(0, 2) = std::nanf("");
  src.at(1, 0) = std::nanf("");
  src.at(1, 1) = std::nanf("");
  src.at(1, 2) = 5;
  const ScoreTable out = adaptScores(src, {{0, 1}, {2}, {}, {0, 2}});
  EXPECT_EQ(out.predicates(), 4);
  EXPECT_FLOAT_EQ(out.at(0, 0), 2);  // mean of 1 and 3
  EXPECT_TRUE(std::isnan(out.at(0, 1)));
  EXPECT_TRUE(std::isnan(out.at(0, 2)));  // maps to nothing
  EXPECT_FLOAT_EQ(out.at(0, 3), 1);       // the NaN source is left out of the mean
  EXPECT_TRUE(std::isnan(out.at(1, 0)));
  EXPECT_FLOAT_EQ(out.at(1, 3), 5);
}

TEST(ScoreTableLayout, PairOrder) {
  // (0,1),(0,2),(1,0),(1,2),(2,0),(2,1)
  EXPECT_EQ(ScoreTable::rowOf(0, 1, 3), 0);
  EXPECT_EQ(ScoreTable::rowOf(0, 2, 3), 1);
  EXPECT_EQ(ScoreTable::rowOf(1, 0, 3), 2);
  EXPECT_EQ(ScoreTable::rowOf(2, 1, 3), 5);
  for (int r = 0; r < 6; ++r) {
    const auto [s, o] = ScoreTable::pairOf(r, 3);
    EXPECT_EQ(ScoreTable::rowOf(s, o, 3), r);
  }
}

}  // namespace
}  // namespace ogsgg
