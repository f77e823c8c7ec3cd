#include "tools/storesep/plan_command.hpp"

#include <cstdio>
#include <optional>
#include <ostream>

#include <nlohmann/json.hpp>

#include "engine/trajectory/history_channels.hpp"
#include "sweep/designs.hpp"
#include "sweep/hashing.hpp"
#include "sweep/planner.hpp"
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
  std::optional<sweep::StudyEstimate> estimate;
  if (request.estimate) estimate = sweep::EstimateStudyDuration(plan, CliRunFunction(trajectory::AnyHistoryChannelNeedsLoads(plan.spec.outputs.channels)), sweep::BuildAirframeFlow, request.threads);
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
  return kExitOk;
}

}  // namespace storesep::cli
