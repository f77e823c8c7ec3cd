#pragma once
// How long a study will take, from a short calibration: a few of its runs are executed for real
// (AirframeFlow build and trajectory timed separately) and scaled to the whole plan, assuming the
// flow builds and trajectories spread evenly over the worker threads.
//
// Thread safety: runs on the calling thread; the run function and flow builder are used by it only.

#include <cstdint>
#include <vector>

#include "sweep/executor.hpp"
#include "sweep/planner.hpp"

namespace storesep::sweep {

struct StudyEstimate {
  std::vector<std::uint64_t> calibration_runs;  ///< run ids executed (empty: no valid run)
  double flow_build_s = 0.0;                    ///< mean wall time of one AirframeFlow build
  double trajectory_s = 0.0;                    ///< mean wall time of one trajectory
  int threads = 1;
  double study_s = 0.0;                         ///< (flows x build + valid runs x trajectory) / threads
};

/// Calibrates on up to `calibration_runs` valid runs taken from different flow groups (the first,
/// then the last, then evenly between) so that Mach and alpha extremes are represented. "auto"
/// field evaluation is resolved per group as the executor resolves it (a tabulated group's build
/// includes its table).
/// threads <= 0 means all cores.
StudyEstimate EstimateStudyDuration(const StudyPlan& plan, const RunFunctionFactory& make_run, const FlowBuilder& build_flow,
                                    int threads, int calibration_runs = 2);

}  // namespace storesep::sweep
