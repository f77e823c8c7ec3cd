#pragma once
// Which shard this process is, and how many threads it was granted, from the scheduler's
// environment: a Slurm job array or an MPI launcher's rank and size (no MPI library is linked; the
// launchers export these variables to every process they start), and the output file a shard
// writes. The environment is passed in as a lookup function, so tests need not touch the process's.
//
// Thread safety: pure functions of their arguments (AffinityCpuCount reads the calling thread's mask).

#include <cstddef>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

namespace storesep::sweep {

/// getenv-like: the value of a variable, or nullptr when it is not set.
using EnvironmentLookup = std::function<const char*(const char*)>;

/// The process environment (std::getenv).
EnvironmentLookup ProcessEnvironment();

struct ShardChoice {
  std::size_t shard = 1;  ///< K, from 1
  std::size_t count = 1;  ///< N
  std::string source;     ///< "--shard 2/4", "SLURM_ARRAY_TASK_ID=5 (SLURM_ARRAY_TASK_MIN=1, ...)", ...
};

struct ShardDetection {
  std::optional<ShardChoice> shard;  ///< none: not sharded
  std::string error;                 ///< set when the variables are present but unusable (an input error)
  std::string note;                  ///< why an MPI size of 1 was not taken as a shard, e.g.
};

/// "K/N" with 1 <= K <= N (digits only); nullopt with the reason in `error` otherwise.
std::optional<ShardChoice> ParseShardOption(const std::string& text, std::string& error);

/// The shard from, in this order: a Slurm job array (SLURM_ARRAY_TASK_ID with SLURM_ARRAY_TASK_COUNT;
/// SLURM_ARRAY_TASK_MIN, default 0, and SLURM_ARRAY_TASK_STEP, default 1: K = (id - min) / step + 1),
/// OMPI_COMM_WORLD_RANK/OMPI_COMM_WORLD_SIZE, PMI_RANK/PMI_SIZE, PMIX_RANK with the first of
/// PMIX_SIZE, OMPI_COMM_WORLD_SIZE, PMI_SIZE, SLURM_STEP_NUM_TASKS, SLURM_NTASKS (K = rank + 1). An MPI
/// size of 1 is no shard (a plain `srun` or `mpirun -np 1` of one sweep); a job array of one task is
/// shard 1/1 (its merge job expects shard files). A job array and an MPI size above 1 together are an
/// error: pass --shard.
ShardDetection ShardFromEnvironment(const EnvironmentLookup& environment);

struct ThreadGrant {
  int threads = 0;     ///< 0: unknown (the executor then takes all cores)
  std::string source;  ///< "SLURM_CPUS_PER_TASK=4", "the affinity mask", ...
};

/// The CPUs the scheduler granted: SLURM_CPUS_PER_TASK when set to a positive integer, else
/// `affinity_cpus` (AffinityCpuCount()) when positive, else unknown.
ThreadGrant GrantedThreads(const EnvironmentLookup& environment, int affinity_cpus);

/// CPUs in the calling thread's affinity mask (sched_getaffinity); 0 if it cannot be read.
int AffinityCpuCount();

/// OUT with ".shard-K-of-N" before its extension: out.h5 -> out.shard-2-of-4.h5 (no extension: appended).
std::filesystem::path ShardOutputPath(const std::filesystem::path& output, std::size_t shard, std::size_t count);

}  // namespace storesep::sweep
