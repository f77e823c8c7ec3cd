#include "sweep/run_outcome.hpp"

namespace storesep::sweep {

using trajectory::TrajectoryStatus;

const char* StatusName(TrajectoryStatus status) {
  switch (status) {
    case TrajectoryStatus::kReachedEndTime: return "reached_end_time";
    case TrajectoryStatus::kCleared: return "cleared";
    case TrajectoryStatus::kCollision: return "collision";
    case TrajectoryStatus::kNonfiniteState: return "nonfinite_state";
    case TrajectoryStatus::kStepTooSmall: return "step_too_small";
    case TrajectoryStatus::kInvalidInput: return "invalid_input";
    case TrajectoryStatus::kInternalError: return "internal_error";
  }
  return "internal_error";
}

bool IsFailure(TrajectoryStatus status) {
  return status == TrajectoryStatus::kInvalidInput || status == TrajectoryStatus::kInternalError ||
         status == TrajectoryStatus::kNonfiniteState || status == TrajectoryStatus::kStepTooSmall;
}

trajectory::TrajectoryResult FailedResult(TrajectoryStatus status, std::string message) {
  trajectory::TrajectoryResult result;
  result.status = status;
  result.message = std::move(message);
  return result;
}

}  // namespace storesep::sweep
