#include <algorithm>
#include <filesystem>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/util/atomic_file.h"
#include "core/util/text.h"
#include "core/util/xz.h"
#include "tests/support/test_paths.h"

namespace ogsgg {
namespace {

using ::testing::HasSubstr;

TEST(Text, MatchKeyAndWords) {
  EXPECT_EQ(matchKey("WalkingFrame"), "walkingframe");
  EXPECT_EQ(matchKey(" walking_frame "), "walkingframe");
  EXPECT_EQ(splitWords("WalkingFrame"), "walking frame");
  EXPECT_EQ(splitWords("sitting_on"), "sitting on");
  EXPECT_EQ(splitWords("TVStand"), "tv stand");
  EXPECT_EQ(splitWords("COCO"), "coco");
  EXPECT_EQ(iriFragment("http://x.org/onto#Cup"), "Cup");
  EXPECT_EQ(iriFragment("http://x.org/onto/Cup"), "Cup");
  EXPECT_EQ(iriFragment("http://x.org/onto/"), "onto");
}

// Image ids sort as a person counts (issue 27): 1, 2, 10, 11, 100, not 1, 10, 100, 11, 2.
TEST(Text, NaturalOrder) {
  std::vector<std::string> ids{"100", "10", "2", "1", "11", "1000", "101", "img10", "img9", "img09", "b", "a10b2", "a10b10", ""};
  std::sort(ids.begin(), ids.end(), [](const std::string& a, const std::string& b) { return naturalLess(a, b); });
  EXPECT_THAT(ids, ::testing::ElementsAre("", "1", "2", "10", "11", "100", "101", "1000", "a10b2", "a10b10", "b", "img9", "img09", "img10"));
  // A strict weak order: irreflexive, and equal numbers spelled with more zeros come after.
  EXPECT_FALSE(naturalLess("7", "7"));
  EXPECT_TRUE(naturalLess("7", "07"));
  EXPECT_FALSE(naturalLess("07", "7"));
  EXPECT_TRUE(naturalLess("99999999999999999999", "100000000000000000000"));  // longer than any integer type
}

TEST(Xz, RoundTripAndDamage) {
  std::string text;
  for (int i = 0; i < 20000; ++i) text += "{\"id\":" + std::to_string(i) + ",\"w\":640}\n";
  auto packed = compressXz(text);
  ASSERT_TRUE(packed);
  EXPECT_TRUE(hasXzMagic(*packed));
  EXPECT_LT(packed->size(), text.size() / 4);
  auto plain = decompressXz(*packed);
  ASSERT_TRUE(plain) << plain.error().what();
  EXPECT_EQ(*plain, text);
  auto truncated = decompressXz(packed->substr(0, packed->size() / 2));
  ASSERT_FALSE(truncated);
  EXPECT_THAT(truncated.error().message, HasSubstr("xz decompression failed"));
  std::string corrupt = *packed;
  corrupt[corrupt.size() / 2] ^= 0x55;
  EXPECT_FALSE(decompressXz(corrupt));
  EXPECT_FALSE(hasXzMagic("plain"));
}

TEST(AtomicFile, ReplacesWholeAndLeavesNoTemporary) {
  const std::string dir = test::scratchDir("atomic");
  const std::string path = dir + "/out.json";
  ASSERT_TRUE(writeFileAtomic(path, "first"));
  ASSERT_TRUE(writeFileAtomic(path, "second version"));
  std::string back;
  ASSERT_TRUE(readFile(path, back));
  EXPECT_EQ(back, "second version");
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  auto s = writeFileAtomic(dir + "/missing/folder/out.json", "x");
  ASSERT_FALSE(s);
  EXPECT_THAT(s.error().what(), HasSubstr("cannot create a temporary file"));
}

}  // namespace
}  // namespace ogsgg
