#pragma once
// `storesep plan SPEC [--json] [--threads N] [--no-estimate] [--shards N]`: expands a study spec into its run
// table without running the study, says how many AirframeFlows it will build and, from a short
// calibration (a couple of its runs executed for real), roughly how long it will take; with
// --shards N, which runs each of N shards gets and how long each will take.

#include <cstddef>
#include <iosfwd>
#include <string>

namespace storesep::cli {

struct PlanRequest {
  std::string spec_file;
  bool json = false;
  int threads = 0;        ///< for the estimate; 0: all cores
  bool estimate = true;   ///< run the calibration
  std::size_t shards = 0;  ///< --shards N: print the partition (sweep/shard_partition.hpp); 0: none
};

/// Exit status: 0 if the spec is valid (invalid runs are listed, not fatal), 2 if it is not.
int RunPlan(const PlanRequest& request, std::ostream& out, std::ostream& err);

}  // namespace storesep::cli
