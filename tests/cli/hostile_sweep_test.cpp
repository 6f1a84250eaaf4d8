// A sweep of hostile variants of valid inputs given to every reader of the `ogsgg` executable: the empty
// file, truncations, single flipped bytes, random bytes, a 1 GB sparse file, a FIFO and /dev/zero. Each run
// must end with exit code 0 (read) or 1 (refused, naming the file), promptly and in bounded memory, with no
// crash, assertion or uncaught exception. The child is spawned here (not through a shell) so that its exit
// status, wall time and peak memory (wait4's ru_maxrss) are its own; a hard 20 s SIGKILL turns a hang into
// a failure instead of a blocked test.

#include <cctype>
#include <cerrno>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include "core/util/text.h"
#include "tests/support/test_files.h"
#include "tests/support/test_paths.h"

extern char** environ;

namespace ogsgg {
namespace {

using test::copyNamesBeside;
using test::slurp;
using test::writeBytes;

namespace fs = std::filesystem;

const std::string kTeresaOwl = test::repoPath("ontologies/teresa.owl");
const std::string kKitchenOwl = test::repoPath("tests/data/ontology/kitchen.owl");
const std::string kKitchenNt = test::repoPath("tests/data/ontology/kitchen.nt");
const std::string kModel = test::repoPath("resources/models/embedded.safetensors");
const std::string kDataset = test::repoPath("sample_data/teresa-like/teresa-like.json");
const std::string kNames = test::repoPath("sample_data/teresa-like/teresa-like-names.json");
const std::string kTeresaFolder = test::repoPath("sample_data/teresa-like/teresa");
const std::string kVectors = test::repoPath("resources/vectors/wordnet-250.vec");

constexpr double kMaxSeconds = 5.0 * test::kTimeScale;
constexpr double kKillSeconds = 20.0;
constexpr long kMaxRssKiB = 1024L * 1024L;  // 1 GiB
constexpr int kFlips = 20;

// ---- helpers (as in hostile_input_test.cpp) ------------------------------------------------------

std::string firstLine(const std::string& text) {
  const size_t end = text.find('\n');
  return text.substr(0, end == std::string::npos ? text.size() : end);
}

std::string commandLine(const std::vector<std::string>& args) {
  std::string line = OGSGG_CLI;
  for (const std::string& a : args) line += " " + a;
  return line;
}

// ---- running the child ---------------------------------------------------------------------------

struct ChildRun {
  bool started = false;
  bool exited = false;  // WIFEXITED
  int code = -1;        // exit code when exited
  int signal = 0;       // terminating signal when not exited
  bool killed = false;  // we sent SIGKILL after kKillSeconds
  double seconds = 0;
  long maxRssKiB = 0;
  std::string out;  // stdout and stderr together
  std::string error;  // why it could not be started
};

/** Runs OGSGG_CLI with `args` (no shell), stdin /dev/null, stdout+stderr to `logPath`; waits with wait4. */
ChildRun runChild(const std::vector<std::string>& args, const std::string& logPath) {
  ChildRun r;
  std::vector<std::string> storage{OGSGG_CLI};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, logPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // The child starts in its own process group with default signal handling, so a kill reaches all of it.
  posix_spawnattr_setpgroup(&attr, 0);
  sigset_t none;
  sigemptyset(&none);
  posix_spawnattr_setsigmask(&attr, &none);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGPIPE);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETPGROUP | POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

  const auto start = std::chrono::steady_clock::now();
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    r.error = std::string("posix_spawn: ") + std::strerror(rc);
    return r;
  }
  r.started = true;

  int status = 0;
  struct rusage usage {};
  for (;;) {
    const pid_t done = wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) {
      r.error = std::string("wait4: ") + std::strerror(errno);
      ::kill(-pid, SIGKILL);
      r.started = false;  // no status to judge: reported as not run
      return r;
    }
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!r.killed && elapsed > kKillSeconds) {
      ::kill(-pid, SIGKILL);  // its process group (POSIX_SPAWN_SETPGROUP above): the child and anything it started
      r.killed = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  r.maxRssKiB = usage.ru_maxrss;  // KiB on Linux: the child's own peak, as wait4 reports it
  if (WIFEXITED(status)) {
    r.exited = true;
    r.code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    r.signal = WTERMSIG(status);
  }
  readFile(logPath, r.out);
  return r;
}

std::string describe(const ChildRun& r) {
  std::ostringstream s;
  if (!r.started) return "not started: " + r.error;
  if (r.exited)
    s << "exit " << r.code;
  else
    s << "signal " << r.signal << " (" << strsignal(r.signal) << ")" << (r.killed ? " after our 20 s SIGKILL" : "");
  s << ", " << r.seconds << " s, peak " << (static_cast<double>(r.maxRssKiB) / 1024.0) << " MiB, first line: \""
    << firstLine(r.out) << "\"";
  return s.str();
}

/** `name` occurs in `text` at the start or after a character that cannot be part of a file name's stem
 *  (so "1.txt" is not found inside "11.txt"). */
bool namesFile(const std::string& text, const std::string& name) {
  if (name.empty()) return false;
  for (size_t at = text.find(name); at != std::string::npos; at = text.find(name, at + 1)) {
    if (at == 0) return true;
    const unsigned char before = static_cast<unsigned char>(text[at - 1]);
    if (!std::isalnum(before) && before != '_' && before != '-' && before != '.') return true;
  }
  return false;
}

// ---- the sweep -----------------------------------------------------------------------------------

enum class Kind { Bytes, Sparse, Fifo, DevZero };

struct Variant {
  std::string name;  // e.g. "flip07", used as the variant's folder name
  Kind kind = Kind::Bytes;
  std::string bytes;
  std::string detail;  // seed and offset for a flip
};

std::vector<Variant> hostileSet(const std::string& base, uint32_t seed) {
  std::vector<Variant> set;
  set.push_back({"empty", Kind::Bytes, "", ""});
  for (int percent : {10, 50, 99}) {
    const size_t n = base.size() * static_cast<size_t>(percent) / 100;
    set.push_back({"trunc" + std::to_string(percent), Kind::Bytes, base.substr(0, n),
                   "first " + std::to_string(n) + " of " + std::to_string(base.size()) + " bytes"});
  }
  std::mt19937 rng(seed);
  for (int i = 0; i < kFlips && !base.empty(); ++i) {
    const size_t offset = std::uniform_int_distribution<size_t>(0, base.size() - 1)(rng);
    const auto mask = static_cast<unsigned char>(std::uniform_int_distribution<int>(1, 255)(rng));
    std::string bytes = base;
    const auto before = static_cast<unsigned char>(bytes[offset]);
    bytes[offset] = static_cast<char>(before ^ mask);
    char name[16];
    std::snprintf(name, sizeof name, "flip%02d", i);
    std::ostringstream detail;
    detail << "seed " << seed << ", flip " << i << ": offset " << offset << " of " << base.size() << ", byte 0x"
           << std::hex << static_cast<int>(before) << " -> 0x" << static_cast<int>(before ^ mask);
    set.push_back({name, Kind::Bytes, std::move(bytes), detail.str()});
  }
  {
    std::string random(64 * 1024, '\0');
    for (char& c : random) c = static_cast<char>(rng() & 0xff);
    set.push_back({"random64k", Kind::Bytes, std::move(random), "seed " + std::to_string(seed) + ", after the flips"});
  }
  set.push_back({"sparse1g", Kind::Sparse, "", "1 GiB sparse (ftruncate)"});
  set.push_back({"fifo", Kind::Fifo, "", "mkfifo, nobody writes"});
  set.push_back({"devzero", Kind::DevZero, "", "/dev/zero as the path"});
  return set;
}

struct Reader {
  std::string name;
  uint32_t seed = 0;
  std::string base;  // the valid bytes every variant is derived from
  /** Prepares the variant's folder `dir` (context files, a folder copy) and returns where the hostile file goes. */
  std::function<std::string(const std::string& dir)> place;
  /** The command line for a hostile file at `file` (or "/dev/zero"), with outputs in `dir`. */
  std::function<std::vector<std::string>(const std::string& file, const std::string& dir)> command;
  /** The hostile file sits inside a folder given to the command (TERESA): /dev/zero becomes a symlink there. */
  bool inFolder = false;
};

/** Runs one reader's command on its valid base; it must succeed, or the sweep proves nothing. */
void expectBaseReads(const Reader& reader, const std::string& root) {
  const std::string dir = root + "/base";
  fs::create_directories(dir);
  const std::string file = reader.place(dir);
  writeBytes(file, reader.base);
  const std::vector<std::string> args = reader.command(file, dir);
  const ChildRun r = runChild(args, dir + "/out.log");
  ASSERT_TRUE(r.exited && r.code == 0) << reader.name << " base input is not read: " << commandLine(args) << "\n"
                                       << describe(r) << "\n" << r.out;
}

void sweep(const Reader& reader) {
  const std::string root = test::scratchDir("hostile-sweep-" + reader.name);
  ASSERT_FALSE(reader.base.empty()) << reader.name;
  expectBaseReads(reader, root);
  if (::testing::Test::HasFatalFailure()) return;

  std::cout << "[ sweep    ] " << reader.name << ": seed " << reader.seed << ", base " << reader.base.size() << " bytes\n";
  for (const Variant& v : hostileSet(reader.base, reader.seed)) {
    const std::string dir = root + "/" + v.name;
    fs::create_directories(dir);
    const std::string file = reader.place(dir);
    std::string given = file;  // the path the command is given (the file, or the folder holding it)
    std::error_code ec;
    switch (v.kind) {
      case Kind::Bytes:
        writeBytes(file, v.bytes);
        break;
      case Kind::Sparse: {
        fs::remove(file, ec);
        const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        ASSERT_GE(fd, 0) << file << ": " << std::strerror(errno);
        ASSERT_EQ(::ftruncate(fd, off_t{1} << 30), 0) << file << ": " << std::strerror(errno);
        ::close(fd);
        break;
      }
      case Kind::Fifo:
        fs::remove(file, ec);
        ASSERT_EQ(::mkfifo(file.c_str(), 0600), 0) << file << ": " << std::strerror(errno);
        break;
      case Kind::DevZero:
        if (reader.inFolder) {
          fs::remove(file, ec);
          fs::create_symlink("/dev/zero", file);
        } else {
          given = "/dev/zero";
        }
        break;
    }

    const std::vector<std::string> args = reader.command(given, dir);
    const int partsBefore = ::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count();
    const ChildRun r = runChild(args, dir + "/out.log");
    if (v.kind == Kind::Sparse) fs::remove(file, ec);  // 1 GB of nothing: not left behind in /tmp

    const std::string what = reader.name + " / " + v.name + (v.detail.empty() ? "" : " (" + v.detail + ")") +
                             "\n  command: " + commandLine(args) + "\n  result: " + describe(r);
    SCOPED_TRACE(what);
    EXPECT_TRUE(r.started) << r.error;
    EXPECT_TRUE(r.exited) << "ended by a signal";
    if (r.exited) {
      EXPECT_TRUE(r.code == 0 || r.code == 1) << "exit code " << r.code;
    }
    if (r.exited && r.code == 1) {
      const std::string fileName = fs::path(file).filename().string();
      const bool named = r.out.find(given) != std::string::npos || r.out.find(file) != std::string::npos ||
                         namesFile(r.out, fileName) || (v.kind == Kind::DevZero && r.out.find("/dev/zero") != std::string::npos) ||
                         // A TERESA folder is one dataset: an inconsistency is reported in the file where it shows
                         // (an emptied 1.txt leaves relations.txt naming objects the image no longer has).
                         (reader.inFolder && r.out.find(fs::path(file).parent_path().string() + "/") != std::string::npos);
      EXPECT_TRUE(named) << "the refusal does not name " << file << ":\n" << r.out;
    }
    EXPECT_EQ(r.out.find("terminate called"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("json.exception"), std::string::npos) << r.out;
    EXPECT_EQ(r.out.find("Assertion"), std::string::npos) << r.out;
    EXPECT_LE(r.seconds, kMaxSeconds);
    EXPECT_LE(r.maxRssKiB, kMaxRssKiB) << "peak " << r.maxRssKiB << " KiB";
    // A variant that passed is removed; what failed is kept for a look.
    if (::testing::UnitTest::GetInstance()->current_test_info()->result()->total_part_count() == partsBefore)
      fs::remove_all(dir, ec);
  }
}

/** A reader whose hostile file is given directly: copied as `fileName` into each variant's folder. */
Reader fileReader(std::string name, uint32_t seed, std::string base, const std::string& fileName,
                  std::function<std::vector<std::string>(const std::string& file, const std::string& dir)> command) {
  Reader r;
  r.name = std::move(name);
  r.seed = seed;
  r.base = std::move(base);
  r.place = [fileName](const std::string& dir) { return dir + "/" + fileName; };
  r.command = std::move(command);
  return r;
}

/** A TERESA folder copied into each variant's folder, with `mutated` (relations.txt, labels.txt, 1.txt) hostile. */
Reader teresaReader(std::string name, uint32_t seed, const std::string& mutated) {
  Reader r;
  r.name = std::move(name);
  r.seed = seed;
  r.base = slurp(kTeresaFolder + "/" + mutated);
  r.inFolder = true;
  r.place = [mutated](const std::string& dir) {
    fs::copy(kTeresaFolder, dir + "/teresa", fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    return dir + "/teresa/" + mutated;
  };
  r.command = [](const std::string&, const std::string& dir) {
    return std::vector<std::string>{"dataset", "convert", dir + "/teresa", "-o", dir + "/out.json"};
  };
  return r;
}

/** Runs predict on the sample dataset into `output` (.zip or .json) and returns the score file's bytes. */
std::string predictedScores(const std::string& output) {
  const std::vector<std::string> args{"predict", "--model", kModel, "--test", kDataset, "-o", output};
  const ChildRun r = runChild(args, output + ".log");
  EXPECT_TRUE(r.exited && r.code == 0) << commandLine(args) << "\n" << describe(r) << "\n" << r.out;
  return slurp(output);
}

std::vector<std::string> evaluateScores(const std::string& file) {
  return {"evaluate", "--ontology", kTeresaOwl, "--test", kDataset, "--scores", file};
}

// ---- one test per reader -------------------------------------------------------------------------

TEST(HostileSweep, RdfXmlOntology) {
  sweep(fileReader("rdfxml", 0x5EED0001u, slurp(kKitchenOwl), "kitchen.owl", [](const std::string& f, const std::string&) {
    return std::vector<std::string>{"ontology", "info", f};
  }));
}

TEST(HostileSweep, TurtleOntology) {
  sweep(fileReader("turtle", 0x5EED0002u, slurp(kTeresaOwl), "teresa.ttl", [](const std::string& f, const std::string&) {
    return std::vector<std::string>{"ontology", "info", f};
  }));
}

TEST(HostileSweep, NTriples) {
  sweep(fileReader("ntriples", 0x5EED0003u, slurp(kKitchenNt), "kitchen.nt", [](const std::string& f, const std::string&) {
    return std::vector<std::string>{"ontology", "info", f};
  }));
}

TEST(HostileSweep, OgsggJsonDataset) {
  Reader r = fileReader("dataset-json", 0x5EED0004u, slurp(kDataset), "teresa-like.json",
                        [](const std::string& f, const std::string&) { return std::vector<std::string>{"dataset", "stats", f}; });
  r.place = [](const std::string& dir) {
    const std::string file = dir + "/teresa-like.json";
    copyNamesBeside(file);
    return file;
  };
  sweep(r);
}

TEST(HostileSweep, OgsggNamesFile) {
  sweep(fileReader("names-json", 0x5EED0005u, slurp(kNames), "teresa-like-names.json",
                   [](const std::string& f, const std::string&) {
                     return std::vector<std::string>{"dataset", "stats", "--names", f, kDataset};
                   }));
}

TEST(HostileSweep, TeresaRelations) { sweep(teresaReader("teresa-relations", 0x5EED0006u, "relations.txt")); }

TEST(HostileSweep, TeresaLabels) { sweep(teresaReader("teresa-labels", 0x5EED0007u, "labels.txt")); }

TEST(HostileSweep, TeresaYolo) { sweep(teresaReader("teresa-yolo", 0x5EED0008u, "1.txt")); }

TEST(HostileSweep, PredicateMapToml) {
  // resources/maps/synth-teresa.toml maps the synthetic vg-like source's predicates, most of which the
  // teresa-like sample does not have (the filter refuses such a map), so the base is that map with the
  // sources the sample lacks left out; "sitting on" is still listed twice, as in the paper's map.
  const std::string base =
      "# synth-teresa.toml restricted to the teresa-like sample's predicates\n"
      "[teresa.predicate_map]\n"
      "\"on top of\"   = [ \"on top of\", \"sitting on\" ]\n"
      "\"below\"       = [ \"below\" ]\n"
      "\"in front of\" = [ \"in front of\" ]\n"
      "\"behind\"      = [ \"behind\" ]\n"
      "\"next to\"     = [ \"next to\" ]\n"
      "\"holding\"     = [ \"holding\" ]\n"
      "\"sitting at\"  = [ \"sitting at\" ]\n"
      "\"sitting on\"  = [ \"sitting on\" ]\n";
  sweep(fileReader("predicate-map", 0x5EED0009u, base, "map.toml", [](const std::string& f, const std::string& dir) {
    return std::vector<std::string>{"dataset",          "filter", kDataset, "-o", dir + "/out.json", "--predicate-map", f,
                                    "--map-name",       "teresa", "--ontology", kTeresaOwl};
  }));
}

TEST(HostileSweep, ScoreJson) {
  const std::string dir = test::scratchDir("hostile-sweep-score-json-base");
  const std::string base = predictedScores(dir + "/base.json");
  ASSERT_FALSE(HasFailure());
  sweep(fileReader("score-json", 0x5EED000Au, base, "scores.json",
                   [](const std::string& f, const std::string&) { return evaluateScores(f); }));
}

TEST(HostileSweep, ScoreZip) {
  const std::string dir = test::scratchDir("hostile-sweep-score-zip-base");
  const std::string base = predictedScores(dir + "/base.zip");
  ASSERT_FALSE(HasFailure());
  sweep(fileReader("score-zip", 0x5EED000Bu, base, "scores.zip",
                   [](const std::string& f, const std::string&) { return evaluateScores(f); }));
}

TEST(HostileSweep, Safetensors) {
  sweep(fileReader("safetensors", 0x5EED000Cu, slurp(kModel), "model.safetensors",
                   [](const std::string& f, const std::string& dir) {
                     return std::vector<std::string>{"predict", "--model", f, "--test", kDataset, "-o", dir + "/out.zip"};
                   }));
}

TEST(HostileSweep, WordVectors) {
  // The first 300 lines of the shipped vectors (the whole file, when it is shorter), the "count dim"
  // header's count set to the lines kept.
  const std::string text = slurp(kVectors);
  std::vector<std::string> lines;
  for (size_t pos = 0; pos < text.size() && lines.size() < 300;) {
    size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    lines.push_back(text.substr(pos, end - pos));
    pos = end + 1;
  }
  ASSERT_FALSE(lines.empty());
  const size_t space = lines[0].find(' ');
  ASSERT_NE(space, std::string::npos) << lines[0];
  ASSERT_EQ(lines[0].find(' ', space + 1), std::string::npos) << "not a \"count dim\" header: " << lines[0];
  lines[0] = std::to_string(lines.size() - 1) + lines[0].substr(space);
  std::string base;
  for (const std::string& line : lines) base += line + "\n";
  sweep(fileReader("word-vectors", 0x5EED000Du, base, "vectors.vec", [](const std::string& f, const std::string&) {
    return std::vector<std::string>{"vectors", "check", f, "--similarity", "person,chair"};
  }));
}

TEST(HostileSweep, ClassesFile) {
  sweep(fileReader("classes", 0x5EED000Eu, "person\nchair\n", "classes.txt", [](const std::string& f, const std::string&) {
    return std::vector<std::string>{"ontology", "constraints", kTeresaOwl, "--classes", f};
  }));
}

}  // namespace
}  // namespace ogsgg
