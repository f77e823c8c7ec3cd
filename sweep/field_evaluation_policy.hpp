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

/// Runs a flow must serve for "auto" to tabulate it. A table pays for itself after
///   N* = T_table / (t_direct - t_tabulated)
/// runs (T_table: the table's build; t_direct, t_tabulated: one run's trajectory with each field,
/// clearance tracking included, flow and table builds excluded), and "auto" asks for about twice
/// that, for the bundled configurations that break even later than the finned reference too.
///
/// Measured for issue 17 (quiet 2-core machine, CPU times of build/bench/field_table_bench,
/// 2026-12-18; the C2 table with its pylon-free second table, field_table.hpp, airframe_flow.hpp):
/// the tables of configs/single_sc_finned.json build in 1.0 s (399k + 63k nodes) and its 1-s
/// trajectory takes 45.2 ms direct and 5.4 ms tabulated, so N* = 1.0 / 0.040 = 25 and 2 N* = 50.
/// The other bundled configurations break even later because their trajectories are cheaper
/// (measured alike with an earlier table, under load: single_sc_unfinned N* = 20, mer_fuselage 27,
/// ter_sc 34, against 16 for the finned reference, i.e. 1.3-2x its N*): 64 keeps "auto" near twice
/// their break-even as well. A cheaper table build lowers N* in proportion: recompute with the
/// formula above. Continuous designs such as a Latin hypercube (one run per flow) and the smoke
/// study (8 runs per flow) stay direct.
inline constexpr std::size_t kAutoTabulateMinRuns = 64;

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
