#pragma once
// `storesep plan SPEC [--json]`: expands a study spec into its run table without running
// anything, and says how many AirframeFlows the study will build.

#include <iosfwd>
#include <string>

namespace storesep::cli {

/// Exit status: 0 if the spec is valid (invalid runs are listed, not fatal), 2 if it is not.
int RunPlan(const std::string& spec_file, bool json, std::ostream& out, std::ostream& err);

}  // namespace storesep::cli
