#pragma once
// What the executor records for one run: its id and the trajectory's result (status, message,
// metrics, time history).

#include <cstdint>

#include "engine/trajectory/trajectory_result.hpp"

namespace storesep::sweep {

struct RunOutcome {
  std::uint64_t run_id = 0;
  trajectory::TrajectoryResult result;
};


/// Whether the status counts as an errored run for the exit code: !trajectory::IsFinished.
/// Collisions are answers, not errors.
bool IsFailure(trajectory::TrajectoryStatus status);

/// A result carrying only a status and a message (a run that never reached the trajectory).
trajectory::TrajectoryResult FailedResult(trajectory::TrajectoryStatus status, std::string message);

}  // namespace storesep::sweep
