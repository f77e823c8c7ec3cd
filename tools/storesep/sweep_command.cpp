#include "tools/storesep/sweep_command.hpp"

#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "engine/assembly/store_case_assembly.hpp"
#include "engine/trajectory/history_channels.hpp"
#include "engine/trajectory/simulate.hpp"
#include "sweep/output_lock.hpp"
#include "sweep/shard_environment.hpp"
#include "sweep/shard_partition.hpp"
#include "sweep/study_runner.hpp"
#include "tools/storesep/exit_codes.hpp"

namespace storesep::cli {
sweep::RunFunctionFactory CliRunFunction(bool record_loads) {
  // The executor asks once per worker thread, so each thread owns its workspace and its
  // clearance-model memo (the model is rebuilt only when a run's geometry differs from the last).
  return [record_loads] {
    auto workspace = std::make_shared<trajectory::TrajectoryWorkspace>();
    auto clearance = std::make_shared<assembly::ClearanceModelMemo>();
    return sweep::RunFunction([workspace, clearance, record_loads](const config::Configuration& config,
                                                                   const flow::AirframeFlow& flow) {
      trajectory::StoreCase store_case = assembly::MakeStoreCase(config, *clearance);
      store_case.integration.record_loads = record_loads;
      return trajectory::SimulateTrajectory(flow, store_case, *workspace);
    });
  };
}

const char* CliRunFunctionName() { return "SimulateTrajectory"; }

int RunSweep(const SweepRequest& request, std::ostream& out, std::ostream& err, bool err_is_terminal) {
  const sweep::StudySpecLoad load = sweep::LoadStudySpec(request.spec_file, request.spec_file);
  if (!load.spec) {
    for (const auto& error : load.errors) err << error << '\n';
    return kExitInvalidInput;
  }
  if (request.threads < 0) {
    err << "--threads " << request.threads << ": must be >= 1\n";
    return kExitInvalidInput;
  }
  if (request.output.empty()) {
    err << "storesep sweep: -o/--output is empty: name the results file\n";
    return kExitInvalidInput;
  }
  const sweep::EnvironmentLookup environment = sweep::ProcessEnvironment();
  std::optional<sweep::ShardChoice> shard;
  if (!request.shard.empty()) {
    std::string error;
    shard = sweep::ParseShardOption(request.shard, error);
    if (!shard) {
      err << "storesep sweep: " << error << '\n';
      return kExitInvalidInput;
    }
  } else {
    const sweep::ShardDetection detected = sweep::ShardFromEnvironment(environment);
    if (!detected.error.empty()) {
      err << "storesep sweep: " << detected.error << '\n';
      return kExitInvalidInput;
    }
    if (!detected.note.empty()) err << "storesep sweep: " << detected.note << '\n';
    shard = detected.shard;
  }
  int threads = request.threads;
  std::string threads_source = "--threads";
  if (threads == 0) {
    const sweep::ThreadGrant grant = sweep::GrantedThreads(environment, sweep::AffinityCpuCount());
    threads = grant.threads;
    threads_source = grant.source.empty() ? "all cores" : grant.source;
  }
  const std::string output =
      shard ? sweep::ShardOutputPath(request.output, shard->shard, shard->count).string() : request.output;
  if (shard) {
    err << "storesep sweep: shard " << shard->shard << "/" << shard->count << " from " << shard->source << ": writing "
        << output << " on " << (threads > 0 ? std::to_string(threads) : std::string("all")) << " threads ("
        << threads_source << ")\n";
  }
  // Before planning, flows or the log: a second sweep on the same output is refused at once instead
  // of both writing one log and one results file.
  std::optional<sweep::OutputLock> lock;
  try {
    std::string refusal;
    lock = sweep::OutputLock::TryAcquire(output, refusal);
    if (!lock) {
      err << "storesep sweep: " << refusal << '\n';
      return kExitInternalError;
    }
  } catch (const std::runtime_error& error) {
    err << "storesep sweep: " << error.what() << '\n';
    return kExitInternalError;
  }
  std::optional<sweep::StudyPlan> planned;
  try {
    planned = sweep::PlanStudy(*load.spec);
  } catch (const sweep::StudyPlanError& error) {
    err << request.spec_file << ": " << error.what() << '\n';
    return kExitInvalidInput;
  }
  const sweep::StudyPlan& plan = *planned;
  sweep::StudyOptions options;
  options.threads = threads;
  if (shard) {
    sweep::ShardPartition partition = sweep::PartitionStudy(plan, shard->count);
    options.shard = sweep::ShardRecord{.shard = static_cast<std::int64_t>(shard->shard),
                                       .shard_count = static_cast<std::int64_t>(shard->count),
                                       .source = shard->source,
                                       .partition_hash = partition.hash,
                                       .partition_rule = sweep::PartitionRuleText(partition.model),
                                       .runs = std::move(partition.shards[shard->shard - 1].runs)};
  }
  options.make_run = CliRunFunction(trajectory::AnyHistoryChannelNeedsLoads(plan.spec.outputs.channels));
  options.info = {.run_function = CliRunFunctionName()};
  options.progress = &err;
  options.progress_terminal = err_is_terminal;
  sweep::StudyOutcome outcome;
  try {
    outcome = sweep::RunStudy(plan, output, options);
  } catch (const sweep::StudyEnvironmentError& error) {
    err << "storesep sweep: " << error.what() << '\n';
    return kExitInternalError;
  } catch (const std::runtime_error& error) {
    err << "storesep sweep: " << error.what() << '\n';
    return kExitInvalidInput;
  }
  // The method's own limit: every supercritical flow is named (its runs ran under "warn" and were
  // refused under "refuse", sweep/executor.hpp).
  for (const sweep::FlowOutcome& flow : outcome.supercritical_flows) {
    const sweep::FlowGroup& group = plan.flows[static_cast<std::size_t>(flow.flow_index)];
    err << "warning: " << request.spec_file << ": flow " << flow.flow_index << " (Mach " << group.mach << ", alpha "
        << group.alpha_deg << " deg, released store " << group.released_store << ", " << group.runs.size()
        << " runs): peak local Mach " << flow.peak_local_mach << " on the " << flow.peak_at
        << " exceeds 1: supercritical, past the method's validity (/flight/above_critical decides warn or refuse)\n";
  }
  out << output << ": " << outcome.runs << (shard ? " runs of shard " + std::to_string(shard->shard) + "/" + std::to_string(shard->count) : std::string(" runs")) << " (" << outcome.resumed << " resumed from the log, "
      << outcome.executed << " recorded now), " << outcome.failed << " failed, " << outcome.flows_built
      << " AirframeFlows built (" << outcome.wing_solutions_built << " wing-pylon lattices solved)\n";
  return outcome.failed > 0 ? kExitRunsFailed : kExitOk;
}

}  // namespace storesep::cli
