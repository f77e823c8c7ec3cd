#pragma once
// A closed-form stand-in trajectory: the released store falls freely from its carriage position
// with its ejection velocity, no aerodynamic loads, no rotation except a constant ejection pitch
// rate. It uses the realized inputs (flight condition, release, mass) so tests, benchmarks and
// the CLI can exercise the sweep end to end before the engine's trajectory is wired in; results
// files written with it say so in their run_function attribute.
//
// Thread safety: stateless; safe to call concurrently.

#include "engine/config/configuration.hpp"
#include "engine/flow/airframe_flow.hpp"
#include "engine/trajectory/trajectory_result.hpp"

namespace storesep::sweep {

inline constexpr const char* kFreeFallRunName = "free_fall_stand_in";

/// Channels dxi_m, deta_m, dzeta_m (m, aircraft frame A, displacement from carriage), dphi_deg,
/// dtheta_deg, dpsi_deg, w_mps (body-z velocity), on t_k = k output_interval_s up to end_time_s.
/// Status kReachedEndTime; kInvalidInput (thrown as std::invalid_argument) without a release.
trajectory::TrajectoryResult FreeFallTrajectory(const config::Configuration& configuration, const flow::AirframeFlow& flow);

}  // namespace storesep::sweep
