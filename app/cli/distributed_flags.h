#pragma once
// The data-parallel flags of `ogsgg train` and `ogsgg experiment`, over the launcher's environment
// (torchrun's WORLD_SIZE / RANK / MASTER_ADDR / MASTER_PORT, SLURM's SLURM_NTASKS / SLURM_PROCID).

#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "core/train/distributed.h"

namespace ogsgg::cli {

struct DistributedFlags {
  int worldSize = 0, rank = -1, masterPort = 0;
  std::string masterAddr;
  double timeoutSeconds = 60;
};

void addDistributedFlags(CLI::App* cmd, DistributedFlags& flags);

/** The settings (environment, then flags, and the training device) in `settings`; the joined group
 *  when there is more than one rank, else null. */
Result<std::unique_ptr<ProcessGroup>> joinGroup(const DistributedFlags& flags, const std::string& device, DistributedOptions& settings);

/** "rank 1/2: " in a distributed run, "" in one process: the prefix of every line a rank prints. */
std::string rankPrefix(const DistributedOptions& settings);

}  // namespace ogsgg::cli
