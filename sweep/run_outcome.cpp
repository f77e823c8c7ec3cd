#include "sweep/run_outcome.hpp"

namespace storesep::sweep {

using trajectory::TrajectoryStatus;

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
