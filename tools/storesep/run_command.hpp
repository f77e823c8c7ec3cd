#pragma once
// `storesep run CONFIG [-o traj.h5 | traj.csv] [--json]`: one trajectory of the configuration's released
// store, its summary on the terminal and its time history in a file or as JSON.

#include <iosfwd>
#include <string>

#include "tools/storesep/display_units.hpp"

namespace storesep::cli {

struct RunRequest {
  std::string config_file;
  std::string output_file;  ///< .h5 or .csv; empty: none
  bool json = false;
  /// Of the text summary and a CSV history; JSON and .h5 stay SI (their names carry the units).
  DisplayUnits units = DisplayUnits::kSI;
  /// --field-evaluation: "direct", "tabulated" or "auto" over the configuration's
  /// /trajectory/field_evaluation; empty: the configuration's. "auto" is direct for one run.
  std::string field_evaluation;
};

/// Exit status (exit_codes.hpp): ok when the trajectory finished (whatever its verdict),
/// runs_failed when it did not (its verdict is undetermined), invalid_input, internal_error.
int RunTrajectory(const RunRequest& request, std::ostream& out, std::ostream& err);

}  // namespace storesep::cli
