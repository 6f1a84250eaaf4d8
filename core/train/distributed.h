#pragma once
// Data-parallel training across processes, as PyTorch's own stack does it: a c10d process group
// (Gloo on CPUs) rendezvousing through a TCPStore at MASTER_ADDR:MASTER_PORT, the ranks handed out by
// a launcher (torchrun, SLURM's srun) or by hand. The c10d headers stay in distributed.cpp.

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include "core/util/result.h"

namespace ogsgg {

struct DistributedOptions {
  int worldSize = 1;
  int rank = 0;
  int localRank = 0;
  std::string masterAddr = "127.0.0.1";
  int masterPort = 29500;
  std::chrono::milliseconds timeout{60'000};  // a collective or the rendezvous that takes longer fails
  bool agentStore = false;  // torchrun's agent already serves the store: every rank connects as a client
  std::string source;       // where the settings came from ("torchrun", "SLURM", "flags"), for messages
  std::string device = "cpu";  // "cuda[:i]": NCCL on that GPU (a CUDA build of LibTorch); else Gloo

  bool distributed() const { return worldSize > 1; }
  Status check() const;
};

/** The settings a launcher leaves in the environment: torchrun's WORLD_SIZE, RANK, LOCAL_RANK,
 *  MASTER_ADDR, MASTER_PORT (and TORCHELASTIC_USE_AGENT_STORE), else SLURM's SLURM_NTASKS,
 *  SLURM_PROCID, SLURM_LOCALID (with MASTER_ADDR / MASTER_PORT, or the defaults). None set: one process.
 *  A malformed value is an error naming the variable. */
Result<DistributedOptions> distributedFromEnvironment();

/** One rank's membership of the job's process group (Gloo, or NCCL for a CUDA device). Every collective is one call over all ranks;
 *  a rank that dies or stalls makes the others' calls fail within the timeout, with the lost ranks
 *  named (each rank keeps a heartbeat in the store). */
class ProcessGroup {
 public:
  /** Joins the group: rank 0 serves the store unless a launcher's agent does; a port in use, a store
   *  that cannot be reached, or ranks that do not all arrive within the timeout are errors. */
  static Result<std::unique_ptr<ProcessGroup>> join(const DistributedOptions& options);
  virtual ~ProcessGroup() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  /** data[i] = the sum of every rank's data[i]: one all-reduce of the whole buffer. */
  virtual Status allreduceSum(float* data, size_t count) = 0;
  virtual Status allreduceSum(double* data, size_t count) = 0;
  /** data[i] = the largest, and below the smallest, of every rank's data[i]. */
  virtual Status allreduceMax(double* data, size_t count) = 0;
  virtual Status allreduceMin(double* data, size_t count) = 0;
  virtual Status barrier() = 0;
};

}  // namespace ogsgg
