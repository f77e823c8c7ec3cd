#include "sweep/executor.hpp"

#include <atomic>
#include <exception>
#include <stdexcept>
#include <thread>

#include <tbb/concurrent_queue.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

namespace storesep::sweep {
namespace {

using trajectory::TrajectoryStatus;

struct QueueItem {
  bool end = false;
  RunOutcome outcome;
};

trajectory::TrajectoryResult RunGuarded(const RunFunction& run, const config::Configuration& configuration,
                                        const flow::AirframeFlow& flow) {
  try {
    return run(configuration, flow);
  } catch (const std::invalid_argument& error) {
    return FailedResult(TrajectoryStatus::kInvalidInput, error.what());
  } catch (const std::exception& error) {
    return FailedResult(TrajectoryStatus::kInternalError, std::string("exception: ") + error.what());
  } catch (...) {
    return FailedResult(TrajectoryStatus::kInternalError, "unknown exception");
  }
}

}  // namespace

ExecutionSummary ExecuteRuns(const StudyPlan& plan, const std::vector<bool>& done, const RunFunctionFactory& make_run,
                             const FlowBuilder& build_flow, RunSink& sink, const ExecutorOptions& options) {
  const int threads = options.threads > 0 ? options.threads : tbb::info::default_concurrency();
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  const auto is_done = [&](std::uint64_t run_id) { return !done.empty() && done[run_id]; };

  tbb::concurrent_bounded_queue<QueueItem> queue;
  queue.set_capacity(static_cast<std::ptrdiff_t>(options.queue_capacity ? options.queue_capacity : 8 * threads));
  ExecutionSummary summary;
  std::exception_ptr sink_error;
  std::thread writer([&] {
    QueueItem item;
    while (true) {
      if (!queue.try_pop(item)) {
        if (!sink_error) {
          try {
            sink.Flush(false);
          } catch (...) {
            sink_error = std::current_exception();
          }
        }
        queue.pop(item);
      }
      if (item.end) break;
      // After a sink failure the queue is still drained so that producers never block forever.
      if (sink_error) continue;
      try {
        sink.Accept(item.outcome);
        ++summary.recorded;
        const bool failed = IsFailure(item.outcome.result.status);
        if (failed) ++summary.failed;
        if (options.progress) options.progress->RunFinished(failed);
      } catch (...) {
        sink_error = std::current_exception();
      }
    }
    if (!sink_error) {
      try {
        sink.Flush(true);
      } catch (...) {
        sink_error = std::current_exception();
      }
    }
  });

  std::atomic<std::size_t> started{0};
  std::atomic<std::size_t> flows_built{0};
  WingSolutionCache wing_solutions;
  const auto claim = [&] { return !options.max_runs || started.fetch_add(1) < *options.max_runs; };
  const auto emit = [&](std::uint64_t run_id, trajectory::TrajectoryResult result) {
    queue.push(QueueItem{false, RunOutcome{run_id, std::move(result)}});
  };

  try {
    for (const PlannedRun& run : plan.runs) {
      if (!run.valid && !is_done(run.run_id) && claim()) emit(run.run_id, FailedResult(TrajectoryStatus::kInvalidInput, run.error));
    }
    tbb::enumerable_thread_specific<RunFunction> run_functions([&] { return make_run(); });
    tbb::parallel_for(std::size_t{0}, plan.flows.size(), [&](std::size_t g) {
      const FlowGroup& group = plan.flows[g];
      std::vector<std::uint64_t> pending_ids;
      for (std::uint64_t id : group.runs) {
        if (!is_done(id)) pending_ids.push_back(id);
      }
      if (pending_ids.empty()) return;
      std::shared_ptr<const flow::AirframeFlow> flow;
      std::optional<trajectory::TrajectoryResult> build_failure;
      {
        // Any valid run of the group describes the same airframe, Mach, alpha and store.
        const MaterializedRun first = MaterializeRun(plan, plan.runs[pending_ids.front()]);
        ++flows_built;
        try {
          if (!first.configuration) throw std::invalid_argument(first.error);
          flow = wing_solutions.Build(group.wing_solution_key, *first.configuration, build_flow);
        } catch (const std::invalid_argument& error) {
          build_failure = FailedResult(TrajectoryStatus::kInvalidInput, std::string("AirframeFlow: ") + error.what());
        } catch (const std::exception& error) {
          build_failure = FailedResult(TrajectoryStatus::kInternalError, std::string("AirframeFlow: ") + error.what());
        }
      }
      tbb::parallel_for(std::size_t{0}, pending_ids.size(), [&](std::size_t k) {
        const std::uint64_t id = pending_ids[k];
        if (!claim()) return;
        if (build_failure) {
          emit(id, *build_failure);
          return;
        }
        const MaterializedRun materialized = MaterializeRun(plan, plan.runs[id]);
        if (!materialized.configuration) {
          emit(id, FailedResult(TrajectoryStatus::kInvalidInput, materialized.error));
          return;
        }
        emit(id, RunGuarded(run_functions.local(), *materialized.configuration, *flow));
      });
      // `flow` goes out of scope here: memory stays bounded by the groups in flight.
    });
  } catch (...) {
    queue.push(QueueItem{true, {}});
    writer.join();
    throw;
  }
  queue.push(QueueItem{true, {}});
  writer.join();
  if (sink_error) std::rethrow_exception(sink_error);
  summary.flows_built = flows_built.load();
  summary.wing_solutions_built = wing_solutions.SolutionsBuilt();
  return summary;
}

}  // namespace storesep::sweep
