#pragma once
// `storesep run CONFIG [-o traj.h5 | traj.csv] [--json]`: one trajectory of the configuration's released
// store, its summary on the terminal and its time history in a file or as JSON.

#include <iosfwd>
#include <string>

namespace storesep::cli {

struct RunRequest {
  std::string config_file;
  std::string output_file;  ///< .h5 or .csv; empty: none
  bool json = false;
};

/// Exit status: 0 the trajectory ran (whatever its physical outcome), 2 invalid input, 1 the
/// trajectory ended in internal_error.
int RunTrajectory(const RunRequest& request, std::ostream& out, std::ostream& err);

}  // namespace storesep::cli
