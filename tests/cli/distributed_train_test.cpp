// `ogsgg train` as a data-parallel job: two real processes on 127.0.0.1 joined through c10d (Gloo, a
// TCPStore on a free port), against one process with --grad-accum 2; a rank killed mid-training; the
// launcher variables and their errors.

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <netinet/in.h>
#include <spawn.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include "core/model/safetensors.h"
#include "tests/support/cli_run.h"
#include "tests/support/test_paths.h"

extern char** environ;

namespace ogsgg {
namespace {

using ::testing::HasSubstr;
using namespace std::chrono_literals;

int freePort() {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = 0;
  socklen_t len = sizeof a;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0) {
    ::close(fd);
    return 0;
  }
  ::close(fd);
  return ntohs(a.sin_port);
}

/** `ogsgg` started in the background with its output in `log`. */
pid_t start(const std::string& args, const std::string& log) {
  const std::string line = std::string("exec ") + OGSGG_CLI + " " + args + " > " + log + " 2>&1";
  pid_t pid = 0;
  const char* argv[] = {"/bin/sh", "-c", line.c_str(), nullptr};
  if (posix_spawn(&pid, "/bin/sh", nullptr, nullptr, const_cast<char**>(argv), environ) != 0) return -1;
  return pid;
}

/** Exit code, or -1 when it has not exited within `limit` (it is then killed). */
int waitFor(pid_t pid, std::chrono::milliseconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (std::chrono::steady_clock::now() < end) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(50ms);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

double maxDifference(const SafeTensors& a, const SafeTensors& b) {
  double d = 0;
  for (const auto& [name, t] : a.tensors) {
    const auto it = b.tensors.find(name);
    if (it == b.tensors.end() || it->second.data.size() != t.data.size()) return 1e9;
    for (size_t i = 0; i < t.data.size(); ++i) d = std::max(d, static_cast<double>(std::abs(t.data[i] - it->second.data[i])));
  }
  return a.tensors.size() == b.tensors.size() ? d : 1e9;
}

struct DistributedTrain : ::testing::Test {
  static void SetUpTestSuite() {
    dir = test::scratchDir("cli-distributed");
    ASSERT_EQ(test::ogsgg("synth --profile teresa-like --images 41 --seed 7 --out " + dir + "/train").code, 0);  // odd: a short last step
    ASSERT_EQ(test::ogsgg("synth --profile teresa-like --images 13 --seed 8 --out " + dir + "/val").code, 0);
  }
  static std::string trainArgs(int epochs) {
    return "train --arch simple-semantic --hidden 64 --lr 1e-3 --epochs " + std::to_string(epochs) + " --patience " + std::to_string(epochs) +
           " --train " + dir + "/train/teresa-like.json --val " + dir + "/val/teresa-like.json";
  }
  static inline std::string dir;
};

TEST_F(DistributedTrain, TwoRanksEqualOneProcessWithGradAccum) {
  const test::CliRun single = test::ogsgg(trainArgs(2) + " --grad-accum 2 -o " + dir + "/single.safetensors");
  ASSERT_EQ(single.code, 0) << single.out;
  const int port = freePort();
  if (port == 0) GTEST_SKIP() << "no loopback network here (127.0.0.1 cannot be bound; scripts/offline.sh brings lo up)";
  const std::string common = trainArgs(2) + " --world-size 2 --master-addr 127.0.0.1 --master-port " + std::to_string(port) + " --dist-timeout 30";
  const pid_t r1 = start(common + " --rank 1 -o " + dir + "/rank1.safetensors", dir + "/rank1.log");
  const pid_t r0 = start(common + " --rank 0 --loss-csv " + dir + "/dist-loss.csv -o " + dir + "/dist.safetensors", dir + "/rank0.log");
  ASSERT_GT(r0, 0);
  ASSERT_GT(r1, 0);
  EXPECT_EQ(waitFor(r0, 120s), 0) << readAll(dir + "/rank0.log");
  EXPECT_EQ(waitFor(r1, 120s), 0) << readAll(dir + "/rank1.log");
  const std::string log0 = readAll(dir + "/rank0.log"), log1 = readAll(dir + "/rank1.log");
  // Both ranks compared their weights element by element before rank 0 wrote them; rank 1 wrote nothing.
  EXPECT_THAT(log0, HasSubstr("rank 0/2: weights identical on all 2 ranks"));
  EXPECT_THAT(log1, HasSubstr("rank 1/2: weights identical on all 2 ranks"));
  EXPECT_THAT(log0, HasSubstr("all-reduce"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/rank1.safetensors"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/dist-loss.csv"));
  auto a = SafeTensors::read(dir + "/single.safetensors"), b = SafeTensors::read(dir + "/dist.safetensors");
  ASSERT_TRUE(a) << a.error().what();
  ASSERT_TRUE(b) << b.error().what();
  EXPECT_LE(maxDifference(*a, *b), 1e-5);
  // And the accumulation is not a no-op: a plain single-process run lands elsewhere.
  ASSERT_EQ(test::ogsgg(trainArgs(2) + " -o " + dir + "/plain.safetensors").code, 0);
  auto c = SafeTensors::read(dir + "/plain.safetensors");
  ASSERT_TRUE(c);
  EXPECT_GT(maxDifference(*a, *c), 1e-4);
}

// Rank 0 writes the checkpoint, every rank resumes from it: 2 epochs + resume to 3 = 3 epochs straight.
TEST_F(DistributedTrain, CheckpointAndResumeAcrossRanks) {
  if (freePort() == 0) GTEST_SKIP() << "no loopback network here (127.0.0.1 cannot be bound; scripts/offline.sh brings lo up)";
  auto twoRanks = [&](int epochs, const std::string& extra, const std::string& out) {
    const std::string common = trainArgs(epochs) + " --world-size 2 --master-port " + std::to_string(freePort()) + " " + extra;
    const pid_t r1 = start(common + " --rank 1 -o " + dir + "/ck-r1.st", dir + "/ck1.log");
    const pid_t r0 = start(common + " --rank 0 -o " + dir + "/" + out, dir + "/ck0.log");
    EXPECT_EQ(waitFor(r0, 120s), 0) << readAll(dir + "/ck0.log");
    EXPECT_EQ(waitFor(r1, 30s), 0) << readAll(dir + "/ck1.log");
  };
  twoRanks(3, "", "straight.safetensors");
  twoRanks(2, "--checkpoint " + dir + "/ck", "part.safetensors");
  twoRanks(3, "--checkpoint " + dir + "/ck --resume", "resumed.safetensors");
  // It did resume: both ranks ran the third epoch only.
  for (const char* log : {"/ck0.log", "/ck1.log"}) {
    EXPECT_THAT(readAll(dir + log), HasSubstr("epoch 3/3"));
    EXPECT_THAT(readAll(dir + log), ::testing::Not(HasSubstr("epoch 1/3")));
  }
  auto a = SafeTensors::read(dir + "/straight.safetensors"), b = SafeTensors::read(dir + "/resumed.safetensors");
  ASSERT_TRUE(a && b);
  EXPECT_LE(maxDifference(*a, *b), 1e-6);
}

TEST_F(DistributedTrain, ALostRankStopsTheOtherWithItsName) {
  const int port = freePort();
  if (port == 0) GTEST_SKIP() << "no loopback network here (127.0.0.1 cannot be bound; scripts/offline.sh brings lo up)";
  const std::string common = trainArgs(200) + " --world-size 2 --master-port " + std::to_string(port) + " --dist-timeout 20";
  const pid_t r0 = start(common + " --rank 0 -o " + dir + "/k.safetensors", dir + "/kill0.log");
  const pid_t r1 = start(common + " --rank 1 -o " + dir + "/k1.safetensors", dir + "/kill1.log");
  // Kill rank 1 once it is training (its first epoch is reported).
  const auto until = std::chrono::steady_clock::now() + 60s;
  while (readAll(dir + "/kill1.log").find("epoch 1/") == std::string::npos && std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(50ms);
  ASSERT_THAT(readAll(dir + "/kill1.log"), HasSubstr("epoch 1/")) << readAll(dir + "/kill0.log");
  ::kill(r1, SIGKILL);
  const auto killed = std::chrono::steady_clock::now();
  const int code = waitFor(r0, 25s);  // within the 20 s timeout (and its heartbeat check)
  waitFor(r1, 5s);
  EXPECT_NE(code, 0);
  EXPECT_NE(code, -1) << "rank 0 still ran " << std::chrono::duration<double>(std::chrono::steady_clock::now() - killed).count() << " s later";
  EXPECT_THAT(readAll(dir + "/kill0.log"), HasSubstr("lost rank 1"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/k.safetensors"));
}

TEST_F(DistributedTrain, TheExperimentTrainsOnTwoRanksAndRankZeroWritesTheReport) {
  const int port = freePort();
  if (port == 0) GTEST_SKIP() << "no loopback network here (127.0.0.1 cannot be bound; scripts/offline.sh brings lo up)";
  const std::string common = "experiment --synth 150 --ontology " + test::repoPath("ontologies/teresa.owl") + " --predicate-map " +
                             test::repoPath("resources/maps/vg-teresa.toml") + " --test " +
                             test::repoPath("sample_data/teresa-like/teresa-like.json") +
                             " --arch simple-semantic --epochs 1 --world-size 2 --master-port " + std::to_string(port) + " --out ";
  const pid_t r1 = start(common + dir + "/ex1 --rank 1", dir + "/ex1.log");
  const pid_t r0 = start(common + dir + "/ex0 --rank 0", dir + "/ex0.log");
  EXPECT_EQ(waitFor(r0, 180s), 0) << readAll(dir + "/ex0.log");
  EXPECT_EQ(waitFor(r1, 30s), 0) << readAll(dir + "/ex1.log");
  EXPECT_TRUE(std::filesystem::exists(dir + "/ex0/results.json"));
  EXPECT_TRUE(std::filesystem::exists(dir + "/ex0/loss-simple-semantic-filtered-seed1.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir + "/ex1"));  // rank 1 trained its shards and wrote nothing
  EXPECT_THAT(readAll(dir + "/ex1.log"), HasSubstr("rank 1/2: seed 1: training simple-semantic on the filtered+augmented set"));
}

TEST_F(DistributedTrain, RendezvousErrors) {
  // A port in use.
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof a;
  if (::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) GTEST_SKIP() << "no loopback network here";
  ASSERT_EQ(::listen(fd, 1), 0);
  ASSERT_EQ(::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len), 0);
  test::CliRun r = test::ogsgg(trainArgs(1) + " --world-size 2 --rank 0 --master-port " + std::to_string(ntohs(a.sin_port)) + " -o " + dir + "/x.st");
  ::close(fd);
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("is in use"));
  // Nobody serves the store: rank 1 gives up within the timeout.
  r = test::ogsgg(trainArgs(1) + " --world-size 2 --rank 1 --master-port " + std::to_string(freePort()) + " --dist-timeout 2 -o " + dir + "/x.st");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("cannot reach the rendezvous store"));
  // The launcher's variables, read as torchrun and SLURM set them.
  r = test::ogsgg(trainArgs(1) + " --rank 2 --world-size 2 -o " + dir + "/x.st");
  EXPECT_THAT(r.out, HasSubstr("rank 2 is not in 0..1"));
  r = test::CliRun{};
  {
    const std::string cmd = std::string("WORLD_SIZE=2 ") + OGSGG_CLI + " " + trainArgs(1) + " -o " + dir + "/x.st 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    char buf[4096];
    size_t n;
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
    r.code = WEXITSTATUS(pclose(p));
  }
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("$WORLD_SIZE is set but $RANK is not"));
  {
    const std::string cmd = std::string("SLURM_NTASKS=two SLURM_PROCID=0 ") + OGSGG_CLI + " " + trainArgs(1) + " -o " + dir + "/x.st 2>&1";
    FILE* p = popen(cmd.c_str(), "r");
    char buf[4096];
    size_t n;
    r.out.clear();
    while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
    r.code = WEXITSTATUS(pclose(p));
  }
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("$SLURM_NTASKS is \"two\", not an integer"));
  r = test::ogsgg(trainArgs(1) + " --device cuda -o " + dir + "/x.st");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("this LibTorch has no CUDA"));
  r = test::ogsgg(trainArgs(1) + " --grad-accum 0 -o " + dir + "/x.st");
  EXPECT_EQ(r.code, 1);
  EXPECT_THAT(r.out, HasSubstr("grad-accum must be at least 1"));
}

}  // namespace
}  // namespace ogsgg
