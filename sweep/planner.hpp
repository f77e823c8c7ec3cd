#pragma once
// The planner expands a study spec into a numbered run table without running anything: realized
// inputs, seed, cache key (which AirframeFlow the run needs) and whether its configuration is
// valid. Run ids are sweep-point major: run = point * samples + sample.
//
// Thread safety: a StudyPlan is immutable after PlanStudy; MaterializeRun may be called
// concurrently.

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/assembly/flow_key.hpp"
#include "engine/config/config_checks.hpp"
#include "engine/config/configuration.hpp"
#include "sweep/study_spec.hpp"

namespace storesep::sweep {

/// A column of realized inputs: a sweep axis or a Monte Carlo dispersion.
struct PlanParameter {
  ParameterTarget target;
  bool from_monte_carlo = false;
  bool is_string = false;  ///< released_store values
  std::string unit;        ///< in the base configuration's unit system
};

struct PlannedRun {
  std::uint64_t run_id = 0;
  std::uint64_t sweep_point = 0;
  std::uint64_t sample = 0;
  std::vector<nlohmann::json> inputs;  ///< one per StudyPlan::parameters
  bool valid = false;
  std::string error;           ///< why the run's configuration is invalid (status invalid_input)
  std::uint64_t cache_key = 0;   ///< DigestOf its FlowKey: the flow's printed name (grouping compares keys)
  std::int64_t flow_index = -1;  ///< into StudyPlan::flows; -1 when invalid
};

/// The runs sharing one AirframeFlow.
struct FlowGroup {
  assembly::FlowKey key;            ///< what the group's AirframeFlow is built from
  std::uint64_t cache_key = 0;      ///< DigestOf(key)
  assembly::FlowKey wing_solution_key;  ///< groups with equal keys share one wing-pylon solution
  double mach = 0.0;
  double alpha_deg = 0.0;
  std::string released_store;
  std::vector<std::uint64_t> runs;  ///< ascending
  std::string config_json;          ///< the first run's configuration document
  PlannedRun first_run;             ///< the run `runs.front()` (also without a run table)
};

struct StudyPlan {
  StudySpec spec;
  /// The study-wide id of this plan's run 0. A sweep's plan starts at 0; a refinement round
  /// (`storesep refine`) plans runs that continue a finished study, so its run i is the study's run
  /// first_run_id + i: its Monte Carlo draws (DrawDispersions) and messages use that id, while the
  /// executor, the completion log and `done` index the plan's own runs from 0. A multiple of
  /// the samples per point, so run = sweep point x samples + sample holds study-wide.
  std::uint64_t first_run_id = 0;
  std::string unit_system;  ///< of the base configuration, "SI" or "US"
  std::vector<PlanParameter> parameters;
  std::uint64_t run_count = 0;    ///< sweep points x samples
  std::vector<PlannedRun> runs;   ///< run_count runs in run order; empty without a run table (PlanOptions)
  std::vector<FlowGroup> flows;
  std::uint64_t spec_hash = 0;  ///< of the spec and the base configuration with its overrides
  double output_interval_s = 0.0;
  std::size_t time_count = 0;  ///< samples of the common output grid t_k = k output_interval_s
  std::size_t invalid_runs = 0;
  /// Per flow cache key: the field evaluation ("direct" or "tabulated") that flow's runs recorded
  /// in the study a refinement round continues. Such a flow's "auto" takes it, not the round's own
  /// group size, so one envelope never mixes the modes of a flow. Empty for a sweep.
  std::unordered_map<std::uint64_t, std::string> recorded_field_evaluation;
};

/// A study refused as a whole although each run is valid: its common time grid (the longest end
/// time over the finest interval) has more than config::kMaxOutputSamples samples. An input error.
struct StudyPlanError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

struct PlanOptions {
  /// Keep every run in StudyPlan::runs. Without: each run is expanded, checked and grouped as with
  /// it, and then dropped, so the plan holds the counts, the flows (their run ids and first run)
  /// and the time grid, 8 bytes per run instead of a few hundred (`storesep plan` of a study too
  /// large to print). A plan without its run table cannot be swept or written.
  bool run_table = true;
  /// StudyPlan::first_run_id: 0 for a sweep, the file's run count for a refinement round. Must be
  /// a multiple of the spec's samples per point (std::invalid_argument otherwise).
  std::uint64_t first_run_id = 0;
};

/// Expands and checks every run (in parallel on the current TBB arena, grouped in run order, so
/// the plan does not depend on the thread count). Throws StudyPlanError.
StudyPlan PlanStudy(const StudySpec& spec, const PlanOptions& options = {});

/// A run's configuration document (base + overrides + output interval + realized inputs).
/// Throws std::invalid_argument when an input cannot be placed in the document.
nlohmann::json RunDocument(const StudyPlan& plan, const PlannedRun& run);

struct MaterializedRun {
  nlohmann::json document;
  std::optional<config::Configuration> configuration;  ///< set when valid
  std::string error;                                   ///< formatted diagnostics otherwise
};
/// `memo` (optional, one per thread) spares the carriage checks of a geometry it has seen
/// (config::CarriageCheckMemo); the outcome is the same with or without it.
MaterializedRun MaterializeRun(const StudyPlan& plan, const PlannedRun& run, config::CarriageCheckMemo* memo = nullptr);


}  // namespace storesep::sweep
