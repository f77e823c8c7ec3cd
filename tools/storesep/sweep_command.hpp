#pragma once
// `storesep sweep SPEC -o OUT.h5 [--threads N] [--shard K/N]`: runs a study (or resumes an
// interrupted one of the same spec) and writes its HDF5 results. A shard (--shard, or a Slurm job
// array or MPI launcher found in the environment: sweep/shard_environment.hpp) runs its part of the
// partition (sweep/shard_partition.hpp) into OUT.shard-K-of-N.h5; `storesep merge` joins them.

#include <iosfwd>
#include <string>

#include "sweep/executor.hpp"

namespace storesep::cli {

struct SweepRequest {
  std::string spec_file;
  std::string output;
  int threads = 0;  ///< 0: the CPUs granted (SLURM_CPUS_PER_TASK, the affinity mask)
  std::string shard;  ///< "K/N"; empty: from the environment, if any
};

/// The trajectory the CLI runs: trajectory::SimulateTrajectory with one workspace per worker
/// thread; the results file names it (run_function). `record_loads` (IntegrationOptions): whether
/// the runs' histories need the loads channels; a study that keeps none of them
/// (trajectory::AnyHistoryChannelNeedsLoads of its channels) saves a load evaluation per output time.
sweep::RunFunctionFactory CliRunFunction(bool record_loads = true);
/// The name written to the results file's run_function attribute.
const char* CliRunFunctionName();

/// Exit status (exit_codes.hpp): ok, invalid_input (spec or output), runs_failed (their status and
/// message are in the file), internal_error.
int RunSweep(const SweepRequest& request, std::ostream& out, std::ostream& err, bool err_is_terminal);

}  // namespace storesep::cli
