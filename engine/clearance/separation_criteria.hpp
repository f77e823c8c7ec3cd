#pragma once
// Safe-separation criteria (MIL-STD-1289 style) and their evaluation on one trajectory: a plain
// struct of thresholds (SI units, radians) and a function of plain inputs, so that a trajectory
// summary and a sweep's per-run table use the same rules.
//
// From the sweep layer: fill SeparationCriteria from the study's criteria (every member is
// optional; an absent one is not evaluated; sweep::CriteriaSpec maps member for member, with its
// lengths converted to metres and angles to radians), build CriteriaInputs from a run's TrajectoryResult
// (trajectory::CriteriaInputsFor in engine/trajectory/trajectory_clearance.hpp does it) and call
// EvaluateSeparationCriteria. It is a pure function: thread-safe.

#include <optional>
#include <string>
#include <vector>

namespace storesep::clearance {

struct SeparationCriteria {
  /// Minimum miss distance over the whole trajectory must exceed this (MIL-STD-1289 uses 1 inch
  /// as a floor).
  std::optional<double> min_miss_distance_m;
  /// No collision (contact margin reached). On by default.
  bool no_collision = true;
  /// The store's center of gravity at least this far below carriage (positive down) ...
  std::optional<double> min_vertical_displacement_m;
  /// ... by this time (both given or neither).
  std::optional<double> vertical_displacement_by_s;
  /// Attitude excursions from carriage, while the miss distance is below attitude_window_m (all
  /// the trajectory if absent).
  std::optional<double> max_abs_pitch_rad;
  std::optional<double> max_abs_yaw_rad;
  std::optional<double> max_abs_roll_rad;
  std::optional<double> attitude_window_m;
  /// No tumbling: |pitch rate| bound over the trajectory.
  std::optional<double> max_abs_pitch_rate_radps;
  /// Attitude and pitch-rate criteria look at samples up to this time only (all if absent); the
  /// miss-distance and collision criteria always cover the whole trajectory.
  std::optional<double> evaluate_until_s;
};

/// One output sample of a trajectory, as the criteria need it.
struct CriteriaSample {
  double t_s;
  double dzeta_m;        ///< CG displacement from carriage, positive down (aircraft frame ζ)
  double dtheta_rad;     ///< pitch change from carriage, positive nose up
  double dpsi_rad;       ///< yaw change, positive nose right
  double dphi_rad;       ///< roll change, positive right wing down
  double q_radps;        ///< body pitch rate
  double miss_distance_m;
};

struct CriteriaInputs {
  bool collided = false;
  std::string collision_component;
  double collision_t_s = 0.0;
  double min_miss_distance_m = 0.0;   ///< exact minimum over the trajectory (refined between steps)
  std::string min_miss_component;
  double min_miss_t_s = 0.0;
  double t_end_s = 0.0;
  std::vector<CriteriaSample> samples;  ///< increasing in time (the output grid)
};

struct CriterionOutcome {
  /// "no_collision", "min_miss_distance", "vertical_displacement", "max_abs_pitch", "max_abs_yaw",
  /// "max_abs_roll", "max_abs_pitch_rate"
  std::string name;
  bool passed = true;
  std::string detail;  ///< the value found against the limit (lengths in m, angles in deg, for people)
};

struct SeparationVerdict {
  bool safe = true;
  std::string first_failed;  ///< empty when safe
  std::vector<CriterionOutcome> outcomes;  ///< every criterion evaluated, in the order above
};

/// Evaluates every criterion that is set, in the order of CriterionOutcome::name; the verdict is
/// safe when all pass. Attitude and rate criteria use the samples (the output grid); the miss
/// distance criterion uses the exact minimum.
SeparationVerdict EvaluateSeparationCriteria(const SeparationCriteria& criteria, const CriteriaInputs& inputs);

}  // namespace storesep::clearance
