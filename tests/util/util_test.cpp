#include <algorithm>
#include <chrono>
#include <filesystem>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "core/util/atomic_file.h"
#include "core/util/buffered_output.h"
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

// Issue 28: a save never replaces what is not a regular file. (These run as root in CI: permissions would not stop
// a rename over /dev/null, which the old writer did.)
TEST(AtomicFile, ASymlinksTargetIsWrittenAndTheLinkStays) {
  namespace fs = std::filesystem;
  const std::string dir = test::scratchDir("atomic-symlink");
  fs::create_directories(dir + "/real");
  const std::string target = dir + "/real/out.json", link = dir + "/link.json", dangling = dir + "/dangling.json";
  ASSERT_TRUE(writeFileAtomic(target, "old"));
  fs::create_symlink("real/out.json", link);
  fs::create_symlink("real/new.json", dangling);
  for (const auto& [via, file] : {std::pair{link, target}, std::pair{dangling, dir + "/real/new.json"}}) {
    ASSERT_TRUE(writeFileAtomic(via, "through the link"));
    EXPECT_TRUE(fs::is_symlink(fs::symlink_status(via)));
    std::string back;
    ASSERT_TRUE(readFile(file, back));
    EXPECT_EQ(back, "through the link");
  }
  auto out = BufferedOutput::toFile(link);
  ASSERT_TRUE(out) << out.error().what();
  (*out)->write("streamed");
  ASSERT_TRUE((*out)->finish());
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  std::string back;
  ASSERT_TRUE(readFile(target, back));
  EXPECT_EQ(back, "streamed");
  fs::create_symlink("loop-b", dir + "/loop-a");
  fs::create_symlink("loop-a", dir + "/loop-b");
  auto loop = writeFileAtomic(dir + "/loop-a", "x");
  ASSERT_FALSE(loop);
  EXPECT_THAT(loop.error().what(), HasSubstr("loop of symbolic links"));
}

TEST(AtomicFile, DevicesAreWrittenInPlaceNeverReplaced) {
  namespace fs = std::filesystem;
  ASSERT_TRUE(writeFileAtomic("/dev/null", "gone"));
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  auto out = BufferedOutput::toFile("/dev/null");
  ASSERT_TRUE(out) << out.error().what();
  (*out)->write("gone too");
  ASSERT_TRUE((*out)->finish());
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  if (fs::exists("/dev/full")) {
    auto full = writeFileAtomic("/dev/full", "no room");
    ASSERT_FALSE(full);
    EXPECT_THAT(full.error().what(), HasSubstr("/dev/full: cannot write: No space left on device"));
    EXPECT_TRUE(fs::is_character_file("/dev/full"));
  }
  auto folder = writeFileAtomic(test::scratchDir("atomic-folder"), "x");
  ASSERT_FALSE(folder);
  EXPECT_THAT(folder.error().what(), HasSubstr("is a folder"));
}

TEST(AtomicFile, AFifoIsWrittenWhenReadAndRefusedWhenNot) {
  const std::string fifo = test::scratchDir("atomic-fifo") + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto lonely = writeFileAtomic(fifo, "nobody reads");  // at once, not a wait
  ASSERT_FALSE(lonely);
  EXPECT_THAT(lonely.error().what(), HasSubstr("named pipe that nobody reads"));
  std::string got;
  std::thread reader([&] {
    const int fd = ::open(fifo.c_str(), O_RDONLY);
    char buf[64];
    for (ssize_t n; (n = ::read(fd, buf, sizeof buf)) > 0;) got.append(buf, static_cast<size_t>(n));
    ::close(fd);
  });
  Status written = makeError("not tried");
  for (int tries = 0; tries < 200; ++tries) {  // until the reader has opened its end
    if ((written = writeFileAtomic(fifo, "through the pipe"))) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  reader.join();
  ASSERT_TRUE(written) << written.error().what();
  EXPECT_EQ(got, "through the pipe");
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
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
