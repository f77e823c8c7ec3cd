#pragma once
// `storesep survey loads CONFIG [--mach M] [--alpha-deg A | grid] [--dz-over-d Z | grid]
// [--attitude-deg psi,theta,phi] [--json]`: loads on the released store, at rest relative to the
// aircraft, at carriage or displaced straight down by dz/d store diameters (report figs 16, 17).

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace storesep::cli {

struct SurveyLoadsRequest {
  std::string config_file;
  std::optional<double> mach;
  std::string alpha_deg;      ///< a value or a grid "from:step:to"; empty: the config's
  std::string dz_over_d = "0";
  std::vector<double> attitude_deg;  ///< psi, theta, phi changes from carriage; empty: none
  bool json = false;
};

/// Parses "v" or "from:step:to" (inclusive). Returns an empty list on a malformed text.
std::vector<double> ParseGrid(const std::string& text);

/// Exit status: 0 done, 2 invalid input.
int RunSurveyLoads(const SurveyLoadsRequest& request, std::ostream& out, std::ostream& err);

}  // namespace storesep::cli
