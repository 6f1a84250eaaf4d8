#include "app/cli/distributed_flags.h"

#include <chrono>
#include <csignal>

namespace ogsgg::cli {

void addDistributedFlags(CLI::App* cmd, DistributedFlags& f) {
  cmd->add_option("--world-size", f.worldSize, "data-parallel ranks (default: $WORLD_SIZE as torchrun sets it, or $SLURM_NTASKS)");
  cmd->add_option("--rank", f.rank, "this process's rank (default: $RANK or $SLURM_PROCID)");
  cmd->add_option("--master-addr", f.masterAddr, "rendezvous host, rank 0's (default: $MASTER_ADDR or 127.0.0.1)");
  cmd->add_option("--master-port", f.masterPort, "rendezvous port (default: $MASTER_PORT or 29500)");
  cmd->add_option("--dist-timeout", f.timeoutSeconds, "seconds before a lost or stalled rank stops the others (default 60)");
}

Result<std::unique_ptr<ProcessGroup>> joinGroup(const DistributedFlags& f, const std::string& device, DistributedOptions& d) {
  auto env = distributedFromEnvironment();
  if (!env) return env.error();
  d = *env;
  d.device = device;
  if (f.worldSize > 0) d.worldSize = f.worldSize, d.source = "--world-size / --rank";
  if (f.rank >= 0) d.rank = f.rank;
  if (!f.masterAddr.empty()) d.masterAddr = f.masterAddr;
  if (f.masterPort > 0) d.masterPort = f.masterPort;
  if (!(f.timeoutSeconds > 0)) return makeError("--dist-timeout must be positive");
  d.timeout = std::chrono::milliseconds(static_cast<long long>(f.timeoutSeconds * 1000));
  if (auto s = d.check(); !s) return s.error();
  if (!d.distributed()) return std::unique_ptr<ProcessGroup>();
  // A peer that dies closes its sockets: a write to one must fail (and be reported as "lost rank N"), not raise
  // SIGPIPE, which ended this rank silently (exit by signal 13, nothing in its log).
  std::signal(SIGPIPE, SIG_IGN);
  return ProcessGroup::join(d);
}

std::string rankPrefix(const DistributedOptions& d) {
  return d.distributed() ? "rank " + std::to_string(d.rank) + "/" + std::to_string(d.worldSize) + ": " : "";
}

}  // namespace ogsgg::cli
