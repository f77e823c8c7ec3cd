#include "engine/trajectory/trajectory_result.hpp"

namespace storesep::trajectory {

const char* TrajectoryStatusName(TrajectoryStatus status) {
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

}  // namespace storesep::trajectory
