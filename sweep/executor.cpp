#include "sweep/executor.hpp"

#include <atomic>
#include <exception>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include <tbb/concurrent_queue.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/info.h>
#include <tbb/task_group.h>
#include <tbb/task_arena.h>

#include "engine/assembly/critical_mach_check.hpp"
#include "engine/common/input_error.hpp"
#include "engine/flow/peak_local_mach.hpp"
#include "sweep/field_evaluation_policy.hpp"
#include "sweep/parallel_loop.hpp"

namespace storesep::sweep {
namespace {

using trajectory::TrajectoryStatus;

struct QueueItem {
  bool end = false;
  RunOutcome outcome;
  std::optional<FlowOutcome> flow;  // a flow record instead of a run outcome
};
// Pages from std::allocator, not TBB's default cache_aligned_allocator: that one draws from
// libtbbmalloc's pools, whose reuse of a page between threads ThreadSanitizer cannot see (README,
// "Before a release"); malloc's it can. One item per run, so the allocator's speed does not matter.
using OutcomeQueue = tbb::concurrent_bounded_queue<QueueItem, std::allocator<QueueItem>>;

trajectory::TrajectoryResult RunGuarded(const RunFunction& run, const config::Configuration& configuration,
                                        const flow::AirframeFlow& flow) {
  try {
    return run(configuration, flow);
  } catch (const InputError& error) {
    return FailedResult(TrajectoryStatus::kInvalidInput, error.Located());
  } catch (const std::invalid_argument& error) {
    return FailedResult(TrajectoryStatus::kInvalidInput, error.what());
  } catch (const std::exception& error) {
    return FailedResult(TrajectoryStatus::kInternalError, std::string("exception: ") + error.what());
  } catch (...) {
    return FailedResult(TrajectoryStatus::kInternalError, "unknown exception");
  }
}

// How the writer thread stops the workers when the sink fails (a full disk under the completion
// log): every outcome computed after that would be lost, so no new flow or run is started and the
// TBB work still queued is cancelled. The runs already in flight finish (a trajectory is not
// interruptible) and their outcomes are drained and dropped.
class StopSignal {
 public:
  bool Stopped() const { return stopped_.load(std::memory_order_relaxed); }
  void Stop() {
    stopped_.store(true, std::memory_order_relaxed);
    context_.cancel_group_execution();  // thread-safe; reaches the nested parallel_for of each group
  }
  tbb::task_group_context& Context() { return context_; }

 private:
  std::atomic<bool> stopped_{false};
  tbb::task_group_context context_;
};

// Runs one call on the sink unless an earlier one failed; the first failure is kept for the caller
// and stops the workers.
template <typename SinkCall>
void CallSink(std::exception_ptr& sink_error, StopSignal& stop, SinkCall&& call) {
  if (sink_error) return;
  try {
    call();
  } catch (...) {
    sink_error = std::current_exception();
    stop.Stop();
  }
}

// The writer thread: hands outcomes to the sink in completion order until the end marker, flushing
// it whenever the queue runs dry and once at the end. After a sink failure the queue is still
// drained so that producers never block forever.
void WriteOutcomes(OutcomeQueue& queue, RunSink& sink, ProgressMeter* progress, ExecutionSummary& summary,
                   std::exception_ptr& sink_error, StopSignal& stop) {
  QueueItem item;
  while (true) {
    if (!queue.try_pop(item)) {
      CallSink(sink_error, stop, [&] { sink.Flush(false); });
      queue.pop(item);
    }
    if (item.end) break;
    if (item.flow) {
      CallSink(sink_error, stop, [&] { sink.AcceptFlow(*item.flow); });
      continue;
    }
    CallSink(sink_error, stop, [&] {
      sink.Accept(item.outcome);
      ++summary.recorded;
      const bool failed = IsFailure(item.outcome.result.status);
      if (failed) ++summary.failed;
      if (progress) progress->RunFinished(failed);
    });
  }
  CallSink(sink_error, stop, [&] { sink.Flush(true); });
}

// A group's AirframeFlow, or the result every run of the group records because it could not be built.
struct GroupFlow {
  /// The run the flow was built from, kept so that it is not materialized (patched and parsed) twice.
  std::uint64_t representative_run_id = 0;
  MaterializedRun representative;
  std::shared_ptr<const flow::AirframeFlow> flow;
  std::optional<trajectory::TrajectoryResult> build_failure;
  std::optional<flow::PeakLocalMach> peak;  // set with flow
};

GroupFlow BuildGroupFlow(const StudyPlan& plan, const FlowGroup& group, std::uint64_t representative_run_id,
                         const FlowBuilder& build_flow, WingSolutionCache& wing_solutions, config::CarriageCheckMemo& memo) {
  // Any valid run of the group describes the same airframe, Mach, alpha and store.
  GroupFlow out;
  out.representative_run_id = representative_run_id;
  out.representative = MaterializeRun(plan, plan.runs[representative_run_id], &memo);
  const MaterializedRun& representative = out.representative;
  try {
    if (!representative.configuration) throw std::invalid_argument(representative.error);
    // "auto" field evaluation is decided by the whole group's size, so a resumed study decides
    // alike; a flow that a refinement round continues keeps the mode its runs recorded.
    config::Configuration resolved = *representative.configuration;
    const auto recorded = plan.recorded_field_evaluation.find(group.cache_key);
    if (recorded != plan.recorded_field_evaluation.end()) {
      ApplyRecordedFieldEvaluation(resolved, recorded->second);
    } else {
      ResolveFieldEvaluation(resolved, group.runs.size());
    }
    out.flow = wing_solutions.Build(group.wing_solution_key, resolved, build_flow);
    out.peak = flow::CalcPeakLocalMach(representative.configuration->airframe, *out.flow);
  } catch (const InputError& error) {
    out.build_failure = FailedResult(TrajectoryStatus::kInvalidInput, "AirframeFlow: " + error.Located());
  } catch (const std::invalid_argument& error) {
    out.build_failure = FailedResult(TrajectoryStatus::kInvalidInput, std::string("AirframeFlow: ") + error.what());
  } catch (const std::exception& error) {
    out.build_failure = FailedResult(TrajectoryStatus::kInternalError, std::string("AirframeFlow: ") + error.what());
  }
  return out;
}

// What the worker tasks of one ExecuteRuns call share: the plan, the outcome queue, the run budget
// of options.max_runs, the flow-build count, the wing solutions and each thread's run function.
class StudyExecution {
 public:
  StudyExecution(const StudyPlan& plan, const std::vector<bool>& done, const RunFunctionFactory& make_run,
                 const FlowBuilder& build_flow, const ExecutorOptions& options, OutcomeQueue& queue, StopSignal& stop)
      : plan_(plan),
        done_(done),
        build_flow_(build_flow),
        options_(options),
        queue_(queue),
        stop_(stop),
        run_functions_([&make_run] { return make_run(); }) {}

  // Invalid runs are recorded as such without building anything.
  void RecordInvalidRuns() {
    for (const PlannedRun& run : plan_.runs) {
      if (!run.valid && !IsDone(run.run_id) && Claim()) Emit(run.run_id, FailedResult(TrajectoryStatus::kInvalidInput, run.error));
    }
  }

  // Builds the group's flow once, runs its pending runs in parallel, then lets the flow go, so
  // memory stays bounded by the groups in flight.
  void RunGroup(std::size_t flow_index) {
    const FlowGroup& group = plan_.flows[flow_index];
    std::vector<std::uint64_t> pending_ids;
    for (std::uint64_t id : group.runs) {
      if (!IsDone(id)) pending_ids.push_back(id);
    }
    if (pending_ids.empty() || stop_.Stopped()) return;
    const GroupFlow group_flow =
        BuildGroupFlow(plan_, group, pending_ids.front(), build_flow_, wing_solutions_, check_memos_.local());
    ++flows_built_;
    FlowOutcome flow_outcome;
    flow_outcome.flow_index = static_cast<std::int64_t>(flow_index);
    if (group_flow.peak && !group_flow.peak->surfaces.empty()) {
      flow_outcome.peak_local_mach = group_flow.peak->peak.local_mach;
      flow_outcome.supercritical = group_flow.peak->Supercritical();
      flow_outcome.peak_at = group_flow.peak->peak.surface + ": " + group_flow.peak->peak.location;
    } else if (group_flow.peak) {
      flow_outcome.peak_local_mach = 0.0;  // no airframe surface in the flow (a store alone)
    }
    queue_.push(QueueItem{false, {}, flow_outcome});
    ParallelForIndex(pending_ids.size(), [&](std::size_t k) {
      const std::uint64_t id = pending_ids[k];
      if (!Claim()) return;
      if (group_flow.build_failure) {
        Emit(id, *group_flow.build_failure);
        return;
      }
      std::optional<MaterializedRun> own;
      // The thread's memo spares the carriage checks of the group's geometry (about half of a run's
      // materialization, bench/sweep_bench.cpp BM_MaterializeRun); the configuration is the same.
      if (id != group_flow.representative_run_id) own = MaterializeRun(plan_, plan_.runs[id], &check_memos_.local());
      const MaterializedRun& materialized = own ? *own : group_flow.representative;
      if (!materialized.configuration) {
        Emit(id, FailedResult(TrajectoryStatus::kInvalidInput, materialized.error));
        return;
      }
      // The policy is the run's own: a study may sweep or override /flight/above_critical.
      const assembly::CriticalMachCheck critical = assembly::CheckCriticalMach(
          *materialized.configuration, *group_flow.peak, "run " + std::to_string(id) + " (" + plan_.spec.base_config_display + ")");
      if (critical.refused) {
        ++refused_;
        Emit(id, FailedResult(TrajectoryStatus::kInvalidInput, critical.message));
        return;
      }
      Emit(id, RunGuarded(run_functions_.local(), *materialized.configuration, *group_flow.flow));
    });
  }

  void RunAllGroups() {
    ParallelForIndex(plan_.flows.size(), [&](std::size_t g) { RunGroup(g); }, stop_.Context());
  }

  std::size_t FlowsBuilt() const { return flows_built_.load(); }
  std::size_t WingSolutionsBuilt() const { return wing_solutions_.SolutionsBuilt(); }
  std::size_t Refused() const { return refused_.load(); }

 private:
  bool IsDone(std::uint64_t run_id) const { return !done_.empty() && done_[run_id]; }
  bool Claim() {
    return !stop_.Stopped() && (!options_.max_runs || started_.fetch_add(1) < *options_.max_runs);
  }
  void Emit(std::uint64_t run_id, trajectory::TrajectoryResult result) {
    queue_.push(QueueItem{false, RunOutcome{run_id, std::move(result)}, std::nullopt});
  }

  const StudyPlan& plan_;
  const std::vector<bool>& done_;
  const FlowBuilder& build_flow_;
  const ExecutorOptions& options_;
  OutcomeQueue& queue_;
  StopSignal& stop_;
  tbb::enumerable_thread_specific<RunFunction> run_functions_;
  tbb::enumerable_thread_specific<config::CarriageCheckMemo> check_memos_;  // MaterializeRun spawns no TBB work
  WingSolutionCache wing_solutions_;
  std::atomic<std::size_t> started_{0};
  std::atomic<std::size_t> flows_built_{0};
  std::atomic<std::size_t> refused_{0};
};

}  // namespace

ExecutionSummary ExecuteRuns(const StudyPlan& plan, const std::vector<bool>& done, const RunFunctionFactory& make_run,
                             const FlowBuilder& build_flow, RunSink& sink, const ExecutorOptions& options) {
  const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  OutcomeQueue queue;
  queue.set_capacity(static_cast<std::ptrdiff_t>(options.queue_capacity ? options.queue_capacity : 8 * threads));
  StopSignal stop;
  StudyExecution execution(plan, done, make_run, build_flow, options, queue, stop);
  ExecutionSummary summary;
  std::exception_ptr sink_error;
  std::thread writer([&] { WriteOutcomes(queue, sink, options.progress, summary, sink_error, stop); });
  const auto stop_writer = [&] {
    queue.push(QueueItem{true, {}, std::nullopt});
    writer.join();
  };
  try {
    execution.RecordInvalidRuns();
    // The study's own arena: its thread count stays local (tbb::global_control would change it for
    // the whole process, including other studies and the caller's own TBB work).
    tbb::task_arena arena(threads);
    arena.execute([&] { execution.RunAllGroups(); });
  } catch (...) {
    stop_writer();
    throw;
  }
  stop_writer();
  if (sink_error) std::rethrow_exception(sink_error);
  summary.flows_built = execution.FlowsBuilt();
  summary.wing_solutions_built = execution.WingSolutionsBuilt();
  summary.refused = execution.Refused();
  return summary;
}

}  // namespace storesep::sweep
