#pragma once
// `storesep validate FILE...`: checks configuration files and prints a summary or every error.

#include <iosfwd>
#include <string>
#include <vector>

#include "engine/config/configuration.hpp"

namespace storesep::cli {

/// One line describing a valid configuration, e.g.
/// "configs/ter_sc.json: valid: US units; Mach 0.4, 1524 m, alpha 4 deg; fuselage, wing, 1 pylon, 1 rack, 3 stores; releases S1".
std::string SummarizeConfiguration(const std::string& display_name, const config::Configuration& config);

/// Exit status: 0 if every file is valid, 2 if any is invalid.
int RunValidate(const std::vector<std::string>& files, std::ostream& out, std::ostream& err);

}  // namespace storesep::cli
