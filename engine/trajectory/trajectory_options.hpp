#pragma once
// Options of one trajectory, owned by the trajectory layer (SI units, no frames): the modelling
// options of report 6.2 and the integrator's settings. engine/assembly fills them from a
// configuration's `/trajectory` object; the trajectory layer never sees the configuration.

namespace storesep::trajectory {

/// How the loads see the store's own motion (report 6.2).
enum class TrajectoryMode {
  /// The store sees the air moving past the aircraft minus its own velocity (report eq 33).
  kFreeFlight,
  /// Wind-tunnel captive trajectory: the loads use the aircraft's free stream only, with the
  /// store's attitude offset for its translational motion (store_aerodynamics.hpp).
  kCaptive,
};

/// Modelling options of report 6.2.
struct TrajectoryOptions {
  TrajectoryMode mode = TrajectoryMode::kFreeFlight;
  bool damping = true;         ///< the pitch and yaw damping terms (q, r) of report eq 29
  bool rolling_moment = true;  ///< false: no rolling moment (empennage and total roll coefficient zero)
};

/// Settings of the adaptive Dormand-Prince 5(4) integration and of the output grid.
struct IntegrationOptions {
  double end_time_s = 1.0;           ///< the trajectory ends here unless a collision or failure ends it first
  double output_interval_s = 0.01;   ///< spacing of the time history's output grid, from t = 0
  double relative_tolerance = 1e-8;  ///< per step, on every state component
  double absolute_tolerance = 1e-10; ///< on the SI state (m, m/s, rad/s, quaternion)
  /// Record the history channels that read the loads (HistoryChannelDefinition::needs_loads:
  /// alpha_deg .. q_inf_s_Pa). Each output time then costs one load evaluation of its own (about
  /// a fifth of a 1-s trajectory's evaluations at the default grid); without them the history has
  /// only the channels taken from the dense output and the clearance sample, with the same values.
  bool record_loads = true;
};

}  // namespace storesep::trajectory
