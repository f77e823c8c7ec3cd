#include "tools/storesep/plan_command.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <optional>
#include <ostream>

#include <nlohmann/json.hpp>

#include "engine/trajectory/history_channels.hpp"
#include "sweep/designs.hpp"
#include "sweep/flow_builder.hpp"
#include "sweep/hashing.hpp"
#include "sweep/planner.hpp"
#include "sweep/shard_partition.hpp"
#include "sweep/study_estimate.hpp"
#include "tools/storesep/exit_codes.hpp"
#include "tools/storesep/sweep_command.hpp"

namespace storesep::cli {
namespace {

// The text plan prints one line per run up to this many runs; a larger study is planned without
// keeping its run table (sweep::PlanOptions) and printed as its counts, flows and estimate.
constexpr std::uint64_t kMaxPrintedRuns = 100'000;

std::string ValueText(const nlohmann::json& value) {
  if (value.is_string()) return value.get<std::string>();
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", value.get<double>());
  return buffer;
}


nlohmann::json FlowRow(const sweep::FlowGroup& flow) {
  return {{"cache_key", sweep::HexOf(flow.cache_key)}, {"mach", flow.mach}, {"alpha_deg", flow.alpha_deg},
          {"released_store", flow.released_store}, {"runs", flow.runs.size()}};
}

nlohmann::json RunRow(const sweep::StudyPlan& plan, const sweep::PlannedRun& run) {
  nlohmann::json inputs = nlohmann::json::object();
  for (std::size_t i = 0; i < plan.parameters.size(); ++i) inputs[plan.parameters[i].target.name] = run.inputs[i];
  nlohmann::json row = {{"run", run.run_id}, {"sweep_point", run.sweep_point}, {"sample", run.sample},
                        {"seed", plan.spec.monte_carlo.seed}, {"inputs", inputs},
                        {"status", run.valid ? "planned" : "invalid_input"}};
  if (run.valid) row["cache_key"] = sweep::HexOf(run.cache_key);
  else row["message"] = run.error;
  return row;
}

// `"key": [row, row, ...]`, one row per line, each made by row_at(i) when it is written.
template <typename RowAt>
void StreamArray(std::ostream& out, const char* key, std::size_t count, const RowAt& row_at) {
  out << "  \"" << key << "\": [";
  for (std::size_t i = 0; i < count; ++i) out << (i ? ",\n    " : "\n    ") << row_at(i).dump();
  out << (count ? "\n  ]" : "]");
}
// A shard's estimated wall time: the calibrated build and trajectory times over its flows and runs
// (the partition itself uses the fixed ratio of ShardCostModel, so that it never depends on timing).
double ShardSeconds(const sweep::Shard& shard, const sweep::StudyEstimate& estimate) {
  return (static_cast<double>(shard.flows.size()) * estimate.flow_build_s +
          static_cast<double>(shard.valid_runs) * estimate.trajectory_s) /
         std::max(1, estimate.threads);
}

nlohmann::json PartitionJson(const sweep::StudyPlan& plan, const sweep::ShardPartition& partition,
                             const std::optional<sweep::StudyEstimate>& estimate) {
  nlohmann::json shards = nlohmann::json::array();
  for (std::size_t s = 0; s < partition.shards.size(); ++s) {
    const sweep::Shard& shard = partition.shards[s];
    nlohmann::json flows = nlohmann::json::array();
    for (std::size_t f : shard.flows) flows.push_back(sweep::HexOf(plan.flows[f].cache_key));
    nlohmann::json row = {{"shard", s + 1}, {"runs", shard.runs.size()}, {"invalid_runs", shard.invalid_runs},
                          {"flows", flows}, {"flow_indices", shard.flows}, {"cost_runs", shard.cost},
                          {"run_ranges", sweep::RunRangesText(shard.runs, std::numeric_limits<std::size_t>::max())}};
    if (estimate && !estimate->calibration_runs.empty()) row["estimated_s"] = ShardSeconds(shard, *estimate);
    shards.push_back(row);
  }
  nlohmann::json split = nlohmann::json::array();
  for (const sweep::SplitFlow& flow : partition.split_flows) {
    split.push_back({{"flow_index", flow.flow}, {"cache_key", sweep::HexOf(plan.flows[flow.flow].cache_key)},
                     {"shards", flow.shards}, {"runs", flow.runs}});
  }
  return {{"shard_count", partition.shard_count}, {"rule", sweep::PartitionRuleText(partition.model)},
          {"share_runs", partition.share}, {"partition_hash", sweep::HexOf(partition.hash)}, {"shards", shards},
          {"split_flows", split}};
}

void PrintPartition(std::ostream& out, const sweep::StudyPlan& plan, const sweep::ShardPartition& partition,
                    const std::optional<sweep::StudyEstimate>& estimate) {
  out << partition.shard_count << " shards (partition " << sweep::HexOf(partition.hash)
      << "): " << sweep::PartitionRuleText(partition.model) << '\n';
  for (std::size_t s = 0; s < partition.shards.size(); ++s) {
    const sweep::Shard& shard = partition.shards[s];
    char line[160];
    std::snprintf(line, sizeof line, "shard %zu/%zu: %zu runs (%zu invalid), %zu AirframeFlows, cost %.6g trajectories",
                  s + 1, partition.shard_count, shard.runs.size(), shard.invalid_runs, shard.flows.size(), shard.cost);
    out << line;
    if (estimate && !estimate->calibration_runs.empty()) {
      std::snprintf(line, sizeof line, ", about %.0f s on %d threads", ShardSeconds(shard, *estimate), estimate->threads);
      out << line;
    }
    out << "; runs " << (shard.runs.empty() ? std::string("none") : sweep::RunRangesText(shard.runs)) << '\n';
  }
  for (const sweep::SplitFlow& flow : partition.split_flows) {
    const sweep::FlowGroup& group = plan.flows[flow.flow];
    out << "split: flow " << flow.flow << " (" << sweep::HexOf(group.cache_key) << ", Mach " << group.mach << ", alpha "
        << group.alpha_deg << " deg, " << group.runs.size() << " runs) costs more than the share of "
        << partition.share << " trajectories: " << flow.shards.size() << " pieces of consecutive runs on shards";
    for (std::size_t k = 0; k < flow.shards.size(); ++k) {
      out << (k ? ", " : " ") << flow.shards[k] << " (" << flow.runs[k] << " runs)";
    }
    out << ", each building the flow\n";
  }
}

}  // namespace

int RunPlan(const PlanRequest& request, std::ostream& out, std::ostream& err) {
  const std::string& spec_file = request.spec_file;
  const sweep::StudySpecLoad load = sweep::LoadStudySpec(spec_file, spec_file);
  if (!load.spec) {
    for (const auto& error : load.errors) err << error << '\n';
    return kExitInvalidInput;
  }
  if (request.threads < 0) {
    err << "--threads " << request.threads << ": must be >= 1\n";
    return kExitInvalidInput;
  }
  const std::uint64_t runs =
      sweep::DesignPointCount(load.spec->sweep) * static_cast<std::uint64_t>(load.spec->monte_carlo.samples);
  const bool run_table = request.json || runs <= kMaxPrintedRuns;
  std::optional<sweep::StudyPlan> planned;
  try {
    planned = sweep::PlanStudy(*load.spec, {.run_table = run_table});
  } catch (const sweep::StudyPlanError& error) {
    err << spec_file << ": " << error.what() << '\n';
    return kExitInvalidInput;
  }
  const sweep::StudyPlan& plan = *planned;
  std::optional<sweep::ShardPartition> partition;
  if (request.shards > 0) partition = sweep::PartitionStudy(plan, request.shards);
  std::optional<sweep::StudyEstimate> estimate;
  if (request.estimate) estimate = sweep::EstimateStudyDuration(plan, CliRunFunction(trajectory::AnyHistoryChannelNeedsLoads(plan.spec.outputs.channels)), sweep::CachedFlowBuilder(), request.threads);
  if (request.json) {
    nlohmann::json document;
    document["spec"] = spec_file;
    document["spec_hash"] = sweep::HexOf(plan.spec_hash);
    document["runs"] = plan.run_count;
    document["invalid_runs"] = plan.invalid_runs;
    document["airframe_flows"] = plan.flows.size();
    document["time_samples"] = plan.time_count;
    document["output_interval_s"] = plan.output_interval_s;
    nlohmann::json parameters = nlohmann::json::array();
    for (const auto& p : plan.parameters) {
      parameters.push_back({{"name", p.target.name},
                            {"target", p.target.shortcut.empty() ? p.target.pointer : p.target.shortcut},
                            {"source", p.from_monte_carlo ? "monte_carlo" : "sweep"},
                            {"units", p.unit}});
    }
    document["parameters"] = parameters;
    if (partition) document["partition"] = PartitionJson(plan, *partition, estimate);
    if (estimate) {
      document["estimate"] = {{"calibration_runs", estimate->calibration_runs},
                              {"flow_build_s", estimate->flow_build_s},
                              {"trajectory_s", estimate->trajectory_s},
                              {"threads", estimate->threads},
                              {"study_s", estimate->study_s}};
    }
    // The flow and run tables grow with the study (up to sweep::kMaxStudyRuns rows): each row is
    // written as it is made, never held as one JSON document.
    out << "{\n";
    for (auto it = document.begin(); it != document.end(); ++it) {
      out << "  " << nlohmann::json(it.key()).dump() << ": " << it.value().dump() << ",\n";
    }
    StreamArray(out, "flows", plan.flows.size(), [&](std::size_t i) { return FlowRow(plan.flows[i]); });
    out << ",\n";
    StreamArray(out, "run_table", plan.runs.size(), [&](std::size_t i) { return RunRow(plan, plan.runs[i]); });
    out << "\n}\n";
    return kExitOk;
  }
  if (run_table) {
    out << "run  point  sample";
    for (const auto& p : plan.parameters) out << "  " << p.target.name << (p.unit.empty() || p.unit == "1" ? "" : "[" + p.unit + "]");
    out << "  cache_key  status\n";
    for (const auto& r : plan.runs) {
      out << r.run_id << "  " << r.sweep_point << "  " << r.sample;
      for (const auto& value : r.inputs) out << "  " << ValueText(value);
      out << "  " << (r.valid ? sweep::HexOf(r.cache_key) : std::string("-")) << "  "
          << (r.valid ? std::string("planned") : "invalid_input: " + r.error) << '\n';
    }
  } else {
    out << "run table not printed: " << plan.run_count << " runs, more than " << kMaxPrintedRuns
        << " (every run was checked; `plan --json` streams the table)\n";
  }
  out << plan.run_count << " runs (" << plan.invalid_runs << " invalid), " << plan.flows.size()
      << " distinct AirframeFlows to build, " << plan.time_count << " output times every " << plan.output_interval_s
      << " s; Monte Carlo seed " << plan.spec.monte_carlo.seed << ", spec hash " << sweep::HexOf(plan.spec_hash) << '\n';
  if (estimate && !estimate->calibration_runs.empty()) {
    char line[256];
    std::snprintf(line, sizeof line,
                  "estimate: about %.0f s on %d threads (calibrated on %zu runs: AirframeFlow build %.3f s, trajectory %.3f s each)\n",
                  estimate->study_s, estimate->threads, estimate->calibration_runs.size(), estimate->flow_build_s,
                  estimate->trajectory_s);
    out << line;
  } else if (estimate) {
    out << "estimate: none (no valid run to calibrate on)\n";
  }
  if (partition) PrintPartition(out, plan, *partition, estimate);
  return kExitOk;
}

}  // namespace storesep::cli
