#pragma once
// Integrates one released store's six-degree-of-freedom motion relative to the aircraft (report
// section 6, App. II) in the aircraft frame A, with an adaptive Dormand-Prince 5(4) integrator
// (Boost.Odeint, dense output), ejector strokes located as events, outputs resampled on the
// output grid.
//
// Thread safety: SimulateTrajectory reads its inputs only and writes only the workspace; many
// trajectories may run concurrently on one AirframeFlow, each with its own workspace.

#include "engine/flow/airframe_flow.hpp"
#include "engine/trajectory/store_aerodynamics.hpp"
#include "engine/trajectory/store_case.hpp"
#include "engine/trajectory/trajectory_result.hpp"

namespace storesep::trajectory {

/// Per-thread scratch space, reusable across trajectories.
struct TrajectoryWorkspace {
  AerodynamicsWorkspace aerodynamics;
};

/// Never throws for a physical outcome: a NaN state, a collapsing step or an exception inside
/// the model ends the trajectory with the matching status and a message.
TrajectoryResult SimulateTrajectory(const flow::AirframeFlow& airframe, const StoreCase& store_case,
                                    TrajectoryWorkspace& workspace);

}  // namespace storesep::trajectory
