#include "core/train/distributed.h"

#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <thread>

#include <torch/csrc/distributed/c10d/PrefixStore.hpp>
#include <torch/csrc/distributed/c10d/ProcessGroupGloo.hpp>
#include <torch/csrc/distributed/c10d/TCPStore.hpp>
#include <torch/torch.h>
#ifdef OGSGG_WITH_NCCL
// Only in a CUDA build of LibTorch (core/train/CMakeLists.txt defines it): written and reviewed, never run
// here, since Debian's libtorch-dev is CPU-only and these machines have no GPU.
#include <torch/csrc/distributed/c10d/ProcessGroupNCCL.hpp>
#endif

#include "core/util/text.h"

namespace ogsgg {

namespace {

using namespace std::chrono_literals;

Result<std::optional<int>> envInt(const char* name) {
  const char* v = std::getenv(name);
  if (!v || !*v) return std::optional<int>();
  try {
    size_t used = 0;
    const int x = std::stoi(v, &used);
    if (used != std::strlen(v)) throw std::invalid_argument(v);
    return std::optional<int>(x);
  } catch (...) {
    return makeError(std::string("$") + name + " is \"" + v + "\", not an integer");
  }
}

std::string seconds(std::chrono::milliseconds t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g s", static_cast<double>(t.count()) / 1000.0);
  return buf;
}

std::string joinRanks(const std::vector<int>& ranks) {
  std::vector<std::string> s;
  for (int r : ranks) s.push_back(std::to_string(r));
  return join(s, ", ");
}

class C10dGroup : public ProcessGroup {
 public:
  C10dGroup(const DistributedOptions& o, c10::intrusive_ptr<c10d::TCPStore> store, c10::intrusive_ptr<c10d::ProcessGroup> pg)
      : m_options(o), m_device(o.device), m_store(std::move(store)), m_pg(std::move(pg)) {
    // The heartbeat has its own connection to the store (a client is not shared between threads).
    m_beatStore = connect(m_options, false);
    m_beat = std::thread([this] {
      std::unique_lock lock(m_mutex);
      while (!m_stop) {
        try {
          m_beatStore->add("ogsgg/beat/" + std::to_string(m_options.rank), 1);
        } catch (...) {
          // The store is gone (rank 0 died): the next collective reports it.
        }
        m_wake.wait_for(lock, 250ms, [this] { return m_stop; });
      }
    });
  }
  ~C10dGroup() override {
    {
      std::lock_guard lock(m_mutex);
      m_stop = true;
    }
    m_wake.notify_all();
    if (m_beat.joinable()) m_beat.join();
  }

  static c10::intrusive_ptr<c10d::TCPStore> connect(const DistributedOptions& o, bool server) {
    c10d::TCPStoreOptions so;
    so.port = static_cast<std::uint16_t>(o.masterPort);
    so.isServer = server;
    so.numWorkers = o.worldSize;
    so.waitWorkers = false;  // the process group's rendezvous waits, with its own timeout
    so.timeout = o.timeout;
    return c10::make_intrusive<c10d::TCPStore>(o.masterAddr, so);
  }

  int rank() const override { return m_options.rank; }
  int size() const override { return m_options.worldSize; }

  Status allreduceSum(float* data, size_t count) override { return reduce(data, count, torch::kFloat32, c10d::ReduceOp::SUM); }
  Status allreduceSum(double* data, size_t count) override { return reduce(data, count, torch::kFloat64, c10d::ReduceOp::SUM); }
  Status allreduceMax(double* data, size_t count) override { return reduce(data, count, torch::kFloat64, c10d::ReduceOp::MAX); }
  Status allreduceMin(double* data, size_t count) override { return reduce(data, count, torch::kFloat64, c10d::ReduceOp::MIN); }

  Status barrier() override {
    try {
      m_pg->barrier()->wait(m_options.timeout);
      return okStatus();
    } catch (const std::exception& e) {
      return lost("barrier", e.what());
    }
  }

 private:
  Status reduce(void* data, size_t count, torch::Dtype type, c10d::ReduceOp op) {
    try {
      const torch::Tensor host = torch::from_blob(data, {static_cast<int64_t>(count)}, torch::TensorOptions().dtype(type));
      // NCCL reduces device memory: the buffer goes to the GPU and back (Gloo works on it in place).
      std::vector<at::Tensor> tensors{m_device.is_cpu() ? host : host.to(m_device)};
      c10d::AllreduceOptions ro;
      ro.reduceOp = op;
      ro.timeout = m_options.timeout;
      m_pg->allreduce(tensors, ro)->wait(m_options.timeout);
      if (!m_device.is_cpu()) host.copy_(tensors.front().to(torch::kCPU));
      return okStatus();
    } catch (const std::exception& e) {
      return lost("all-reduce", e.what());
    }
  }

  // After a failed collective: which ranks stopped beating? Read every heartbeat, wait a second, read again.
  Status lost(const std::string& what, const std::string& why) {
    std::string detail = why.substr(0, why.find('\n'));
    std::vector<int> gone;
    try {
      DistributedOptions quick = m_options;
      quick.timeout = 3s;
      auto probe = connect(quick, false);
      std::vector<int64_t> before;
      for (int r = 0; r < m_options.worldSize; ++r) before.push_back(probe->add("ogsgg/beat/" + std::to_string(r), 0));
      std::this_thread::sleep_for(1200ms);
      for (int r = 0; r < m_options.worldSize; ++r)
        if (r != m_options.rank && probe->add("ogsgg/beat/" + std::to_string(r), 0) == before[static_cast<size_t>(r)]) gone.push_back(r);
    } catch (...) {
      if (!m_options.agentStore) gone = {0};  // the store lived in rank 0's process
    }
    std::string message = "distributed training (rank " + std::to_string(m_options.rank) + " of " + std::to_string(m_options.worldSize) + "): ";
    if (gone.empty()) message += what + " failed: " + detail;
    else if (gone == std::vector<int>{0} && !m_options.agentStore)
      message += "lost rank 0 (it hosts the rendezvous store at " + m_options.masterAddr + ":" + std::to_string(m_options.masterPort) +
                 "): " + what + " failed: " + detail;
    else message += "lost rank" + std::string(gone.size() > 1 ? "s " : " ") + joinRanks(gone) + " (no heartbeat): " + what + " failed: " + detail;
    return makeError(message);
  }

  DistributedOptions m_options;
  torch::Device m_device;
  c10::intrusive_ptr<c10d::TCPStore> m_store, m_beatStore;
  c10::intrusive_ptr<c10d::ProcessGroup> m_pg;
  std::thread m_beat;
  std::mutex m_mutex;
  std::condition_variable m_wake;
  bool m_stop = false;
};

}  // namespace

Status DistributedOptions::check() const {
  if (worldSize < 1) return makeError("the world size must be at least 1, got " + std::to_string(worldSize) + " (" + source + ")");
  if (rank < 0 || rank >= worldSize)
    return makeError("rank " + std::to_string(rank) + " is not in 0.." + std::to_string(worldSize - 1) + " (" + source + ")");
  if (masterPort < 1 || masterPort > 65535) return makeError("the rendezvous port must be in 1..65535, got " + std::to_string(masterPort));
  if (masterAddr.empty()) return makeError("no rendezvous address (MASTER_ADDR or --master-addr)");
  if (timeout.count() <= 0) return makeError("the distributed timeout must be positive");
  return okStatus();
}

Result<DistributedOptions> distributedFromEnvironment() {
  DistributedOptions o;
  std::optional<int> world, rank, local, port, tasks, procid, localid;
  const std::pair<const char*, std::optional<int>*> vars[] = {{"WORLD_SIZE", &world},      {"RANK", &rank},          {"LOCAL_RANK", &local},
                                                              {"MASTER_PORT", &port},      {"SLURM_NTASKS", &tasks}, {"SLURM_PROCID", &procid},
                                                              {"SLURM_LOCALID", &localid}};
  for (const auto& [name, value] : vars) {
    auto v = envInt(name);
    if (!v) return v.error();
    *value = *v;
  }
  if (const char* a = std::getenv("MASTER_ADDR"); a && *a) o.masterAddr = a;
  if (port) o.masterPort = *port;
  if (world) {
    o.source = "torchrun's WORLD_SIZE / RANK";
    o.worldSize = *world;
    if (!rank) return makeError("$WORLD_SIZE is set but $RANK is not");
    o.rank = *rank;
    o.localRank = local.value_or(o.rank);
    const char* agent = std::getenv("TORCHELASTIC_USE_AGENT_STORE");
    o.agentStore = agent && std::string(agent) == "True";
  } else if (tasks) {
    o.source = "SLURM's SLURM_NTASKS / SLURM_PROCID";
    o.worldSize = *tasks;
    if (!procid) return makeError("$SLURM_NTASKS is set but $SLURM_PROCID is not");
    o.rank = *procid;
    o.localRank = localid.value_or(0);
  } else {
    o.source = "one process";
  }
  if (auto s = o.check(); !s) return s.error();
  return o;
}

Result<std::unique_ptr<ProcessGroup>> ProcessGroup::join(const DistributedOptions& o) {
  if (auto s = o.check(); !s) return s.error();
  const std::string where = o.masterAddr + ":" + std::to_string(o.masterPort);
  const std::string me = "rank " + std::to_string(o.rank) + " of " + std::to_string(o.worldSize);
  c10::intrusive_ptr<c10d::TCPStore> store;
  const bool server = o.rank == 0 && !o.agentStore;
  try {
    store = C10dGroup::connect(o, server);
  } catch (const std::exception& e) {
    const std::string why = std::string(e.what()).substr(0, std::string(e.what()).find('\n'));
    if (server && (why.find("in use") != std::string::npos || why.find("EADDRINUSE") != std::string::npos))
      return makeError("distributed training (" + me + "): the rendezvous port " + where + " is in use (choose another MASTER_PORT / --master-port)");
    if (server) return makeError("distributed training (" + me + "): cannot serve the rendezvous store at " + where + ": " + why);
    return makeError("distributed training (" + me + "): cannot reach the rendezvous store at " + where + " within " + seconds(o.timeout) +
                     " (is rank 0 running, and MASTER_ADDR / MASTER_PORT the same on every rank?): " + why);
  }
  if (o.device != "cpu") {
#ifdef OGSGG_WITH_NCCL
    try {
      auto options = c10d::ProcessGroupNCCL::Options::create();
      options->timeout = o.timeout;
      auto prefixed = c10::make_intrusive<c10d::PrefixStore>("ogsgg/nccl", store);
      auto pg = c10::make_intrusive<c10d::ProcessGroupNCCL>(prefixed, o.rank, o.worldSize, options);
      return std::unique_ptr<ProcessGroup>(std::make_unique<C10dGroup>(o, store, pg));
    } catch (const std::exception& e) {
      return makeError("distributed training (" + me + "): NCCL on " + o.device + ": " + std::string(e.what()).substr(0, std::string(e.what()).find('\n')));
    }
#else
    return makeError("distributed training on " + o.device + " needs NCCL, which only a CUDA build of LibTorch has (Debian's libtorch-dev is CPU-only)");
#endif
  }
  try {
    auto options = c10d::ProcessGroupGloo::Options::create(o.timeout);
    const bool loopback = o.masterAddr == "127.0.0.1" || o.masterAddr == "localhost";
    options->devices.push_back(loopback ? c10d::ProcessGroupGloo::createDeviceForHostname("127.0.0.1")
                                        : c10d::ProcessGroupGloo::createDefaultDevice());
    auto prefixed = c10::make_intrusive<c10d::PrefixStore>("ogsgg/gloo", store);
    auto pg = c10::make_intrusive<c10d::ProcessGroupGloo>(prefixed, o.rank, o.worldSize, options);
    return std::unique_ptr<ProcessGroup>(std::make_unique<C10dGroup>(o, store, pg));
  } catch (const std::exception& e) {
    const std::string why = std::string(e.what()).substr(0, std::string(e.what()).find('\n'));
    return makeError("distributed training (" + me + "): the ranks did not all join at " + where + " within " + seconds(o.timeout) + ": " + why);
  }
}

}  // namespace ogsgg
