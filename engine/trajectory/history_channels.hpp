#pragma once
// The channels of a trajectory's time history, each defined once: its name (which carries its
// unit), unit, meaning and how its value follows from one output sample. Recorder, results
// writers, `storesep schema results` and the channel checks of study specs all read this table.
// Positions and velocities in the aircraft frame A (ξ forward, η right, ζ down), and beside them
// (channels named *_E_*) in the air-mass frame E: inertial, at rest in the undisturbed air, its
// origin and axes those of A at release (t = 0; frames.md). Body rates in the store body frame B;
// angles in degrees at this edge.

#include <span>
#include <string>
#include <string_view>

#include "engine/clearance/clearance_tracker.hpp"
#include "engine/common/vector_types.hpp"
#include "engine/trajectory/store_aerodynamics.hpp"

namespace storesep::trajectory {

/// Everything a channel may read at one output time.
struct OutputSample {
  Vec3 dp_cg_A = Vec3::Zero();  ///< CG displacement from its carriage position, m
  double dpsi_rad = 0.0;        ///< attitude change from carriage (report fig 9): yaw, nose right
  double dtheta_rad = 0.0;      ///< pitch, nose up
  double dphi_rad = 0.0;        ///< roll, right wing down
  double axis_angle_rad = 0.0;  ///< angle between the store axis and its carriage axis (branch-free)
  Vec3 v_cg_A = Vec3::Zero();   ///< CG velocity relative to the aircraft, m/s
  Vec3 w_AB_B = Vec3::Zero();   ///< body rates p, q, r, rad/s
  Vec3 dp_cg_E = Vec3::Zero();  ///< CG displacement in E from the carriage CG position at release, E axes, m
  Vec3 v_cg_E = Vec3::Zero();   ///< CG velocity in E (relative to the undisturbed air), E axes, m/s
  double dpsi_E_rad = 0.0;      ///< attitude relative to E minus the carriage attitude (report fig 9): yaw
  double dtheta_E_rad = 0.0;    ///< pitch
  double dphi_E_rad = 0.0;      ///< roll
  /// Angle between the store axis x_B and the CG's velocity through the undisturbed air, [0, π].
  double alpha_total_rad = 0.0;
  /// Aerodynamic roll angle atan2(v_y, v_z) of that velocity in B: 0 with the air from below the
  /// store (pure α), +π/2 with the air from its right (pure β > 0); 0 when α_total = 0.
  double phi_aero_rad = 0.0;
  const AerodynamicLoads* loads = nullptr;  ///< the loads at this sample (null unless the loads channels are recorded)
  clearance::ClearanceSample clearance;     ///< nearest counting component (none: NaN, -1)
};

struct HistoryChannelDefinition {
  const char* name;         ///< e.g. "dzeta_m"
  const char* unit;         ///< e.g. "m"; "1" for coefficients, "index" for component indices
  const char* description;  ///< one line for `storesep schema results` and the layout document
  double (*value)(const OutputSample&);
  /// Reads OutputSample::loads: recorded only with IntegrationOptions::record_loads, which costs
  /// one load evaluation per output time (the other channels come from the dense output).
  bool needs_loads = false;
};

/// Every channel a trajectory records, in recording order.
std::span<const HistoryChannelDefinition> HistoryChannelDefinitions();

/// Whether a trajectory recording the channels `names` needs IntegrationOptions::record_loads:
/// some channel reads the loads (an unknown name counts as one, so nothing is left out).
bool AnyHistoryChannelNeedsLoads(std::span<const std::string> names);

/// The channel named `name`, or null.
const HistoryChannelDefinition* FindHistoryChannel(std::string_view name);

}  // namespace storesep::trajectory
