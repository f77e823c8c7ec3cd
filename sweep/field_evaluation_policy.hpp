#pragma once
// When "auto" field evaluation (/trajectory/field_evaluation, engine/flow/airframe_flow.hpp)
// tabulates a flow: when it serves enough runs to pay for its table.
//
// Thread safety: pure functions.

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>

#include "engine/config/configuration.hpp"

namespace storesep::sweep {

/// Runs a flow must serve for "auto" to tabulate it. Measured on the bundled configurations
/// (tests/trajectory/tabulated_field_test.cpp, 2-core machine under load, 1-s trajectories):
/// the table of configs/single_sc_finned.json costs about 2.7 s to build (284k nodes and 235k
/// cell centres evaluated directly); its trajectory takes 0.22 s direct and 0.037 s tabulated, a
/// saving of 0.18 s per run, so the table pays for itself after about 15 runs; cheaper
/// trajectories (single_sc_unfinned: 0.089 s direct, 0.026 s tabulated) need about 45. The build
/// cost and the saving both scale with the cost of one direct point evaluation, so the ratio is
/// about (table nodes + cells) / (points evaluated per trajectory). 32 runs returns at least twice
/// the table's cost on the finned reference; continuous designs such as a Latin hypercube (one run
/// per flow) and the smoke study (8 runs per flow) stay direct.
inline constexpr std::size_t kAutoTabulateMinRuns = 32;

/// Replaces "auto" by "tabulated" when the flow serves at least kAutoTabulateMinRuns runs (all
/// of its group, done or not, so that a resumed study resolves it the same way), else by "direct".
void ResolveFieldEvaluation(config::Configuration& configuration, std::size_t runs_served);

/// Sets the mode a run recorded ("direct" or "tabulated", result field field_evaluation), so a
/// rerun evaluates its field as the study did; any other value (an older file) leaves "auto" to
/// resolve as for a one-run flow.
void ApplyRecordedFieldEvaluation(config::Configuration& configuration, const std::string& recorded);

/// Per flow cache key (16 hex digits, /runs/cache_key): the mode ("direct" or "tabulated") its runs
/// recorded (/runs/field_evaluation), for a refinement round to continue (StudyPlan::
/// recorded_field_evaluation). Runs with an empty key or another mode (invalid runs, runs whose
/// trajectory did not start, older files) are skipped. Throws std::invalid_argument when the two
/// columns differ in length or a key is not hexadecimal.
std::unordered_map<std::uint64_t, std::string> RecordedFieldEvaluationOfFlows(std::span<const std::string> cache_keys,
                                                                               std::span<const std::string> modes);

}  // namespace storesep::sweep
