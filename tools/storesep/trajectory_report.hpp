#pragma once
// One trajectory's result as the subcommands that produce one (run, rerun) show it: a terminal
// summary, a JSON document and a CSV time history.

#include <iosfwd>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/trajectory/trajectory_result.hpp"
#include "tools/storesep/display_units.hpp"

namespace storesep::cli {

/// Header `t_s,<channel>,...`, one row per output time, 12 significant digits. In US units the
/// dimensional channels are converted and renamed (dzeta_m -> dzeta_ft; display_units.hpp).
bool WriteHistoryCsv(const trajectory::TimeHistory& history, const std::string& path,
                     DisplayUnits units = DisplayUnits::kSI);

/// Status, metrics, end of stroke, maxima (degrees) and the whole history.
nlohmann::json TrajectoryJson(const trajectory::TrajectoryResult& result);

/// Status, effort, end of stroke, ten rows of the motion, the final state, clearance and verdict.
void PrintTrajectorySummary(const trajectory::TrajectoryResult& result, DisplayUnits units, std::ostream& out);

}  // namespace storesep::cli
