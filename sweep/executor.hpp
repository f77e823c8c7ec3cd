#pragma once
// Runs a plan: groups of runs sharing an AirframeFlow, each flow built exactly once and released
// when its group is done, runs spread over the study's own tbb::task_arena (so its thread count
// changes nothing else in the process) with one run function (and workspace) per worker thread,
// outcomes pushed through a bounded queue to a single writer thread that feeds a RunSink. A run
// that fails is recorded with its status and message; nothing stops the study but a failing sink
// (the completion log on a full disk), which stops it at once.
//
// Thread safety: ExecuteRuns is not reentrant for one sink; the run functions it creates are each
// used by one thread at a time; the sink is called from the writer thread only.

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "engine/config/configuration.hpp"
#include "engine/flow/airframe_flow.hpp"
#include "engine/trajectory/trajectory_result.hpp"
#include "sweep/flow_builder.hpp"
#include "sweep/planner.hpp"
#include "sweep/progress_meter.hpp"
#include "sweep/run_outcome.hpp"

namespace storesep::sweep {

/// One trajectory. Throwing std::invalid_argument records the run as invalid_input, any other
/// exception as internal_error (with its what()).
using RunFunction = std::function<trajectory::TrajectoryResult(const config::Configuration&, const flow::AirframeFlow&)>;

/// Called once on each worker thread that runs trajectories, to make that thread's RunFunction;
/// the function it returns owns the thread's workspace (tbb::enumerable_thread_specific).
using RunFunctionFactory = std::function<RunFunction()>;

/// Receives outcomes on the writer thread, in completion order.
class RunSink {
 public:
  virtual ~RunSink() = default;
  virtual void Accept(const RunOutcome& outcome) = 0;
  /// What a flow's build taught (its peak local Mach number), before any of its runs' outcomes.
  virtual void AcceptFlow(const FlowOutcome& outcome) { (void)outcome; }
  /// Called when the queue runs dry and at the end (`final`).
  virtual void Flush(bool final) { (void)final; }
};

struct ExecutorOptions {
  /// Concurrency of the study's tbb::task_arena (0: all cores); process-wide TBB settings and
  /// other arenas are left alone.
  int threads = 0;
  std::size_t queue_capacity = 0;   ///< 0: 8 per thread
  /// Stop after starting this many runs (the rest stay undone), to test interruption and resume.
  std::optional<std::size_t> max_runs;
  ProgressMeter* progress = nullptr;
};

struct ExecutionSummary {
  std::size_t recorded = 0;     ///< outcomes handed to the sink
  std::size_t failed = 0;       ///< of those, IsFailure(status)
  std::size_t flows_built = 0;  ///< successful or not
  std::size_t wing_solutions_built = 0;  ///< lattices factored and solved (one per assembly::WingSolutionKeyOf)
  std::size_t refused = 0;  ///< runs recorded invalid_input because their flow is supercritical under "refuse"
};

/// Runs every run of `plan` with `done[run_id] == false` (invalid runs are recorded without
/// running). Each flow built gets its peak local Mach number (flow::CalcPeakLocalMach), handed to
/// the sink before its runs; a run whose configuration says /flight/above_critical "refuse" and whose
/// flow is supercritical is recorded invalid_input with the reason, and the study goes on. `done` may be empty (nothing done).
/// The first exception of the sink stops the workers (no flow or run starts after it, TBB work not yet
/// started is cancelled; the runs in flight finish and their outcomes are dropped) and is rethrown on
/// the caller's thread once the pool has drained.
ExecutionSummary ExecuteRuns(const StudyPlan& plan, const std::vector<bool>& done, const RunFunctionFactory& make_run,
                             const FlowBuilder& build_flow, RunSink& sink, const ExecutorOptions& options);

}  // namespace storesep::sweep
