#include "sweep/study_runner.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <stdexcept>

#include "sweep/completion_log.hpp"
#include "sweep/hashing.hpp"
#include "sweep/study_status.hpp"

namespace storesep::sweep {
namespace {

// Feeds the completion log; flushing when the queue runs dry keeps kill -9 losses to the
// outcomes still in the queue. Only the channels the results file stores are logged: a trajectory
// records some thirty, a study usually keeps a handful, and at a 1 ms output interval the rest
// would be most of the log.
class LogSink : public RunSink {
 public:
  LogSink(CompletionLog& log, const std::vector<std::string>& channels) : log_(log), channels_(channels) {}
  void Accept(const RunOutcome& outcome) override {
    log_.Append(outcome, channels_);
    if (++since_flush_ >= 64) Flush(false);
  }
  void AcceptFlow(const FlowOutcome& outcome) override { log_.AppendFlow(outcome); }
  void Flush(bool final) override {
    log_.Flush(final);
    since_flush_ = 0;
  }

 private:
  CompletionLog& log_;
  const std::vector<std::string>& channels_;
  std::size_t since_flush_ = 0;
};

void SyncFile(const std::filesystem::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw std::runtime_error(path.string() + ": cannot open to sync");
  ::fsync(fd);
  ::close(fd);
}

std::size_t CountFailures(const std::filesystem::path& log_path, const LogIndex& index) {
  std::ifstream in(log_path, std::ios::binary);
  std::size_t failed = 0;
  for (const std::int64_t offset : index.offset_of_run) {
    if (offset >= 0 && RowIsFailure(ReadLoggedRun(in, index, offset, log_path.string()).fields)) ++failed;
  }
  return failed;
}

}  // namespace

std::filesystem::path LogPathOf(const std::filesystem::path& output) { return output.string() + ".log"; }
std::filesystem::path TemporaryPathOf(const std::filesystem::path& output) { return output.string() + ".tmp"; }

namespace {

// The runs of `plan` into the completion log at `log_path` (resuming what it holds), then, when
// every run is logged, `write(temporary, index)` and the atomic rename of `temporary` over `output`. What
// a sweep and a refinement round share.
StudyOutcome RunLoggedStudy(const StudyPlan& plan, const std::filesystem::path& output,
                            const std::filesystem::path& log_path, const std::filesystem::path& temporary,
                            const StudyOptions& options, const std::function<void(const std::filesystem::path&, const LogIndex&)>& write,
                            const std::filesystem::path& progress_path = {}) {
  StudyOutcome outcome;
  const ShardRecord* shard = options.shard ? &*options.shard : nullptr;
  outcome.runs = shard ? shard->runs.size() : plan.runs.size();
  const RecordBounds bounds = RecordBoundsOf(plan.time_count, plan.spec.outputs.channels);
  std::uint64_t log_hash = plan.spec_hash;
  if (shard) {
    log_hash = HashString("shard " + std::to_string(shard->shard) + "/" + std::to_string(shard->shard_count), log_hash);
    if (!shard->runs.empty()) log_hash = HashBytes(shard->runs.data(), shard->runs.size() * sizeof(std::uint64_t), log_hash);
  }
  try {
    CompletionLog log(log_path, log_hash, plan.runs.size(), bounds);
    // The runs of other shards count as done: the executor skips them (and their flows).
    std::vector<bool> done(plan.runs.size(), shard != nullptr);
    if (shard) {
      for (const std::uint64_t id : shard->runs) done.at(id) = false;
    }
    for (std::size_t i = 0; i < done.size(); ++i) done[i] = done[i] || log.Existing().offset_of_run[i] >= 0;
    outcome.resumed = log.Existing().logged;
    if (!progress_path.empty()) {
      // For `storesep status`: what the log does not say (sweep/study_status.hpp).
      (void)WriteProgressRecord(progress_path,
                          {.spec_hash = HexOf(plan.spec_hash),
                           .runs = outcome.runs,
                           .study_runs = plan.runs.size(),
                           .shard = shard ? shard->shard : 0,
                           .shard_count = shard ? shard->shard_count : 0,
                           .time_count = plan.time_count,
                           .channels = plan.spec.outputs.channels,
                           .started_unix_s = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(),
                           .resumed = outcome.resumed});
    }
    std::optional<ProgressMeter> meter;
    if (options.progress) meter.emplace(*options.progress, options.progress_terminal, outcome.runs, outcome.resumed);
    LogSink sink(log, plan.spec.outputs.channels);
    ExecutorOptions executor;
    executor.threads = options.threads;
    executor.max_runs = options.max_runs;
    executor.progress = meter ? &*meter : nullptr;
    const ExecutionSummary summary = ExecuteRuns(plan, done, options.make_run, options.build_flow, sink, executor);
    if (meter) meter->Finish();
    outcome.executed = summary.recorded;
    outcome.flows_built = summary.flows_built;
    outcome.wing_solutions_built = summary.wing_solutions_built;
  } catch (const CompletionLogWriteError& error) {
    // The executor stopped the workers at the failed write; what reached the log is kept.
    const auto kept = IndexCompletionLog(log_path, bounds);
    const std::size_t logged = kept ? kept->logged : 0;
    throw StudyEnvironmentError(std::string(error.what()) + "; the sweep stopped: " + std::to_string(logged) + " of " +
                                std::to_string(outcome.runs) + " runs are logged in " + log_path.string() +
                                "; free space and run the same sweep again to resume");
  }
  const auto index = IndexCompletionLog(log_path, bounds);
  // Something removed the log under us: what this call recorded went with it, and nothing is left
  // to write the results file from.
  if (!index) {
    throw StudyEnvironmentError(log_path.string() + ": the completion log was removed while the study ran; " +
                                std::to_string(outcome.executed) +
                                " runs recorded by this sweep are lost and the results file was not written; run "
                                "the sweep again");
  }
  outcome.failed = CountFailures(log_path, *index);
  for (const auto& [flow_index, flow] : index->flows) {
    if (flow.supercritical) outcome.supercritical_flows.push_back(flow);
  }
  if (index->logged < outcome.runs) return outcome;
  // A failure here (a full disk, an unwritable folder) is the environment's: the log is complete
  // and kept, so running the same sweep again only writes the file.
  try {
    write(temporary, *index);
    SyncFile(temporary);
    std::filesystem::rename(temporary, output);
  } catch (const std::exception& error) {
    // A partial file would hold the space a full disk needs back (a directory in its way is left).
    std::error_code ignored;
    if (std::filesystem::is_regular_file(temporary, ignored)) std::filesystem::remove(temporary, ignored);
    throw StudyEnvironmentError(std::string(error.what()) + "; every run is logged in " + log_path.string() +
                                ": run the same command again to write the results file");
  }
  SyncFile(output.has_parent_path() ? output.parent_path() : std::filesystem::path("."));
  std::filesystem::remove(log_path);
  if (!progress_path.empty()) {
    std::error_code ignored;
    std::filesystem::remove(progress_path, ignored);
  }
  outcome.complete = true;
  return outcome;
}

}  // namespace

StudyOutcome RunStudy(const StudyPlan& plan, const std::filesystem::path& output, const StudyOptions& options) {
  const auto log_path = LogPathOf(output);
  if (std::filesystem::exists(output) && !std::filesystem::exists(log_path)) {
    throw std::runtime_error(output.string() + " exists (a finished study); remove it to run again");
  }
  return RunLoggedStudy(plan, output, log_path, TemporaryPathOf(output), options, [&](const std::filesystem::path& temporary, const LogIndex& index) {
    if (options.shard) WriteShardResultsFile(temporary, plan, log_path, index, options.info, *options.shard);
    else WriteResultsFile(temporary, plan, log_path, index, options.info);
  }, ProgressPathOf(output));
}

std::filesystem::path RefinementLogPathOf(const std::filesystem::path& results) { return results.string() + ".refine.log"; }
std::filesystem::path RefinementTemporaryPathOf(const std::filesystem::path& results) {
  return results.string() + ".refine.tmp";
}

StudyOutcome RunRefinementRound(const StudyPlan& round_plan, const std::filesystem::path& results,
                                const StudyOptions& options, const RefinementTarget& target) {
  if (!std::filesystem::is_regular_file(results)) throw std::runtime_error(results.string() + ": no such results file");
  const auto log_path = RefinementLogPathOf(results);
  return RunLoggedStudy(round_plan, results, log_path, RefinementTemporaryPathOf(results), options,
                        [&](const std::filesystem::path& temporary, const LogIndex& index) {
                          AppendResultsFile(temporary, results, round_plan, log_path, index, target.round);
                          if (target.before_replace) target.before_replace(temporary);
                        });
}

}  // namespace storesep::sweep
