#include "sweep/planner.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <stdexcept>

#include <tbb/enumerable_thread_specific.h>

#include "engine/common/units.hpp"
#include "engine/config/config_checks.hpp"
#include "engine/config/config_document.hpp"
#include "sweep/designs.hpp"
#include "sweep/hashing.hpp"
#include "sweep/monte_carlo.hpp"
#include "sweep/parallel_loop.hpp"
#include "sweep/parameters.hpp"

namespace storesep::sweep {
namespace {

using nlohmann::json;

std::string RunLabel(std::uint64_t run_id) { return "run " + std::to_string(run_id); }

// What a flow group records of its first run, taken while that run's configuration is checked
// so that the run is not materialized twice.
struct GroupFacts {
  double mach = 0.0;
  double alpha_deg = 0.0;
  std::string released_store;
};

GroupFacts GroupFactsOf(const config::Configuration& configuration) {
  return {configuration.flight.mach, units::RadiansToDegrees(configuration.flight.alpha_rad),
          configuration.release ? configuration.release->store : ""};
}

// The group whose first run is `run` (valid), named by its key. Its document is rebuilt (a patch,
// not a parse) since only a group's first run needs it.
FlowGroup NewFlowGroup(const StudyPlan& plan, const PlannedRun& run, assembly::FlowKey key, GroupFacts facts) {
  FlowGroup group;
  group.cache_key = run.cache_key;
  group.wing_solution_key = assembly::WingSolutionKeyOf(key);
  group.key = std::move(key);
  group.mach = facts.mach;
  group.alpha_deg = facts.alpha_deg;
  group.released_store = std::move(facts.released_store);
  group.config_json = RunDocument(plan, run).dump();
  return group;
}

}  // namespace

json RunDocument(const StudyPlan& plan, const PlannedRun& run) {
  json document = plan.spec.base_document;
  if (plan.spec.outputs.output_interval_s) {
    document["trajectory"]["output_interval_s"] = *plan.spec.outputs.output_interval_s;
  }
  // The released store decides which store type the store shortcuts address, so it goes first.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i = 0; i < plan.parameters.size(); ++i) {
      const bool store_choice = plan.parameters[i].target.shortcut == "released_store";
      if (store_choice == (pass == 0)) ApplyParameter(document, plan.parameters[i].target, run.inputs[i]);
    }
  }
  return document;
}

MaterializedRun MaterializeRun(const StudyPlan& plan, const PlannedRun& run, config::CarriageCheckMemo* memo) {
  MaterializedRun out;
  try {
    out.document = RunDocument(plan, run);
  } catch (const std::exception& error) {
    out.error = RunLabel(plan.first_run_id + run.run_id) + ": " + error.what();
    return out;
  }
  config::Diagnostics diagnostics;
  config::Configuration configuration = config::ParseConfiguration(out.document, diagnostics, memo);
  if (!diagnostics.Empty()) {
    const auto lines = diagnostics.Format(RunLabel(plan.first_run_id + run.run_id));
    for (std::size_t i = 0; i < lines.size(); ++i) out.error += (i ? "\n" : "") + lines[i];
    return out;
  }
  out.configuration = std::move(configuration);
  return out;
}

StudyPlan PlanStudy(const StudySpec& spec, const PlanOptions& options) {
  const std::uint64_t first_run_id = options.first_run_id;
  StudyPlan plan;
  plan.spec = spec;
  if (first_run_id % static_cast<std::uint64_t>(std::max(1, spec.monte_carlo.samples)) != 0) {
    throw std::invalid_argument("first run id " + std::to_string(first_run_id) + " is not a multiple of the " +
                                std::to_string(spec.monte_carlo.samples) + " samples per sweep point");
  }
  plan.first_run_id = first_run_id;
  plan.unit_system = spec.base_document.value("units", "SI") == "US" ? "US" : "SI";
  for (const auto& axis : spec.sweep.axes) {
    plan.parameters.push_back({axis.target, false, IsStringShortcut(axis.target.shortcut),
                               ParameterUnit(axis.target, plan.unit_system)});
  }
  for (const auto& d : spec.monte_carlo.dispersions) {
    plan.parameters.push_back({d.target, true, !d.dispersion.IsNumeric(), ParameterUnit(d.target, plan.unit_system)});
  }
  plan.spec_hash = HashString(spec.base_document.dump(), HashString(spec.document.dump()));

  const auto points = ExpandDesign(spec.sweep);
  const auto samples = static_cast<std::uint64_t>(spec.monte_carlo.samples);
  plan.run_count = points.size() * samples;
  if (options.run_table) plan.runs.reserve(plan.run_count);
  // Runs are checked in parallel a block at a time and grouped in run order after each block, so
  // the flow keys and times in memory are one block's, whatever the study's size (and, without a
  // run table, the runs too).
  constexpr std::size_t kBlockRuns = 1024;
  std::vector<PlannedRun> block(std::min<std::size_t>(plan.run_count, kBlockRuns));
  std::vector<std::optional<assembly::FlowKey>> keys(block.size());
  std::vector<GroupFacts> facts(keys.size());
  std::vector<double> end_times(keys.size(), 0.0);
  std::vector<double> intervals(keys.size(), 0.0);
  // A study's runs mostly share their airframe geometry: each thread checks a geometry's carriage
  // once (the costliest check) and reuses the result, which is a function of the geometry alone.
  tbb::enumerable_thread_specific<config::CarriageCheckMemo> memos;
  std::unordered_map<assembly::FlowKey, std::size_t, assembly::FlowKeyHash> flow_of_key;
  std::unordered_set<std::uint64_t> printed_names;
  double end_time = 0.0;
  for (std::size_t first = 0; first < plan.run_count; first += kBlockRuns) {
    const std::size_t count = std::min(kBlockRuns, plan.run_count - first);
    ParallelForIndex(count, [&](std::size_t k) {
      const std::size_t i = first + k;
      keys[k].reset();
      PlannedRun& run = block[k];
      run = PlannedRun{};
      run.run_id = i;
      run.sweep_point = i / samples;
      run.sample = i % samples;
      // Reserved to its size: the table holds one such vector per run.
      run.inputs.reserve(plan.parameters.size());
      run.inputs.assign(points[run.sweep_point].begin(), points[run.sweep_point].end());
      for (auto& value : DrawDispersions(spec.monte_carlo, first_run_id + run.run_id)) run.inputs.push_back(std::move(value));
      const MaterializedRun materialized = MaterializeRun(plan, run, &memos.local());
      if (!materialized.configuration) {
        run.error = materialized.error;
        return;
      }
      run.valid = true;
      keys[k] = assembly::FlowKeyOf(*materialized.configuration);
      facts[k] = GroupFactsOf(*materialized.configuration);
      run.cache_key = assembly::DigestOf(*keys[k]);
      end_times[k] = materialized.configuration->trajectory.end_time_s;
      intervals[k] = materialized.configuration->trajectory.output_interval_s;
    });
    for (std::size_t k = 0; k < count; ++k) {
      PlannedRun& run = block[k];
      if (!run.valid) {
        ++plan.invalid_runs;
        if (options.run_table) plan.runs.push_back(std::move(run));
        continue;
      }
      end_time = std::max(end_time, end_times[k]);
      if (plan.output_interval_s == 0.0) plan.output_interval_s = intervals[k];
      // A pointer axis may vary the interval; the common grid takes the finest.
      plan.output_interval_s = std::min(plan.output_interval_s, intervals[k]);
      const auto [it, inserted] = flow_of_key.emplace(*keys[k], plan.flows.size());
      if (inserted) {
        // The digest is the flow's printed name; two different keys with one digest (it covers
        // the main members only) get distinct names, the later one rehashed, in run order.
        while (!printed_names.insert(run.cache_key).second) run.cache_key = HashString("flow", run.cache_key);
        plan.flows.push_back(NewFlowGroup(plan, run, std::move(*keys[k]), std::move(facts[k])));
      }
      run.cache_key = plan.flows[it->second].cache_key;
      run.flow_index = static_cast<std::int64_t>(it->second);
      plan.flows[it->second].runs.push_back(run.run_id);
      if (inserted) plan.flows.back().first_run = run;
      if (options.run_table) plan.runs.push_back(std::move(run));
    }
  }
  for (FlowGroup& flow : plan.flows) flow.runs.shrink_to_fit();
  if (plan.output_interval_s > 0.0) {
    // Each run is within the limit (the reader checks it), but one run's long end time and
    // another's fine interval can still give a grid the results file cannot hold.
    const double grid_samples = config::OutputSampleCount(end_time, plan.output_interval_s);
    if (!(grid_samples <= static_cast<double>(config::kMaxOutputSamples))) {
      char times[96];
      std::snprintf(times, sizeof times, "longest end time %.6g s over the finest /trajectory/output_interval_s %.6g s",
                    end_time, plan.output_interval_s);
      throw StudyPlanError("the study's common time grid (" + std::string(times) + ") has " +
                           config::CountText(grid_samples) + " samples, more than the limit of " +
                           std::to_string(config::kMaxOutputSamples));
    }
    plan.time_count = static_cast<std::size_t>(grid_samples);
  }
  return plan;
}

}  // namespace storesep::sweep
