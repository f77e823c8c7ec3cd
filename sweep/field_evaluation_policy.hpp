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
/// that on the finned reference: kAutoTabulateMinRuns ~ 2 N*(single_sc_finned).
///
/// Re-measured for issue 17 after the direct kernels got faster (2-core machine, loaded by four
/// other builds; CPU times of build/bench/field_table_bench, three runs back to back): the table of
/// configs/single_sc_finned.json builds in 0.59-0.62 s (284k nodes), its 1-s trajectory takes
/// 46.5-49.8 ms direct and 10.5-11.1 ms tabulated, so N* = 0.60 / 0.037 = 16 and 2 N* = 33. The
/// other bundled configurations (minimum wall times of `storesep run CONFIG --json
/// --field-evaluation direct|tabulated`, timing_s, three runs each, same load) break even later
/// because their trajectories are cheaper: single_sc_unfinned 1.20 s / (70 - 9) ms = 20,
/// mer_fuselage 1.03 s / (55 - 17) ms = 27, ter_sc 1.29 s / (49 - 11) ms = 34 (wall times under
/// load; the finned reference measured so gives 1.52 s / (150 - 10) ms = 11, so these N* are
/// uncertain by about 1.5x). Before the faster kernels the figures were 2.7 s / 0.18 s = 15
/// (finned). The table then gained a blend band and a 3-cell margin per grid (field_table.hpp,
/// 399k nodes), so that it hands over smoothly to direct evaluation: on a quiet machine
/// (field_table_bench, 2026-12-18) it builds in 1.11 s and the finned 1-s trajectory takes 45 ms
/// direct and 10.8 ms tabulated, N* = 1.11 / 0.034 = 32 and 2 N* = 65, hence 64. A faster
/// tabulated evaluation lowers N* only a little; a cheaper table build lowers it in proportion:
/// recompute 2 N* with the formula above. The C2 table with its pylon-free second table
/// (field_table.hpp, airframe_flow.hpp; back to back with the previous table, loaded machine, CPU
/// times) builds in 1.06 s instead of 0.97 s and takes the trajectory to 6.0 ms from 8.5 ms
/// (52 ms direct): N* = 1.06 / 0.046 = 23 under that load; scaled to the quiet figures above
/// (1.22 s, 7.6 ms) N* = 1.22 / 0.037 = 33 and 2 N* = 66, so 64 stays. Continuous designs such as a Latin hypercube (one run
/// per flow) and the smoke study (8 runs per flow) stay direct.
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
