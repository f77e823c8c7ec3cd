#pragma once
// Glue between a trajectory and engine/clearance: the store pose from the rigid-body state
// (aircraft frame A), the clearance summary of a finished trajectory and the inputs of the
// safe-separation criteria taken from a TrajectoryResult.
//
// For the sweep layer: clearance::EvaluateSeparationCriteria(criteria, CriteriaInputsFor(result))
// gives a run's verdict under any criteria, without re-running the trajectory.

#include <optional>

#include "engine/clearance/clearance_tracker.hpp"
#include "engine/dynamics/rigid_body.hpp"
#include "engine/trajectory/trajectory_result.hpp"

namespace storesep::trajectory {

clearance::StorePose PoseOf(const dynamics::RigidBodyState& state);

/// Minima per component and overall, and the contact if there was one (no verdict yet).
ClearanceSummary SummarizeClearance(const clearance::ClearanceTracker& tracker,
                                    const std::optional<clearance::Contact>& contact);

/// The criteria's view of a result: exact minimum and contact from its clearance summary, the
/// output samples from its history channels (dzeta_m, dtheta_deg, dpsi_deg, dphi_deg, q_degps,
/// miss_distance_m).
clearance::CriteriaInputs CriteriaInputsFor(const TrajectoryResult& result);

}  // namespace storesep::trajectory
