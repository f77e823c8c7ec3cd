#include "sweep/run_outcome.hpp"

namespace storesep::sweep {

using trajectory::TrajectoryStatus;

bool IsFailure(TrajectoryStatus status) { return !trajectory::IsFinished(status); }

trajectory::TrajectoryResult FailedResult(TrajectoryStatus status, std::string message) {
  trajectory::TrajectoryResult result;
  result.status = status;
  result.message = std::move(message);
  return result;
}

}  // namespace storesep::sweep
