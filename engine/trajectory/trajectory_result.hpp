#pragma once
// What one trajectory returns: a Ceres-style summary (status, message, key metrics) and the time
// history on the output grid. Positions and velocities in the aircraft frame A (ξ forward,
// η right, ζ down), angles in radians, SI units; channel names carry their unit.

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "engine/clearance/separation_criteria.hpp"

namespace storesep::trajectory {

/// How a trajectory ended. Physical outcomes are statuses, never exceptions.
enum class TrajectoryStatus {
  kReachedEndTime,  ///< integrated to the configured end time
  kCollision,       ///< the store reached the airframe (or the contact margin)
  kNonfiniteState,  ///< NaN or infinity in the state or the loads
  kStepTooSmall,    ///< the adaptive step collapsed
  kInvalidInput,    ///< the case could not be set up from its inputs
  kInternalError,   ///< anything else (a bug): the message says what
};

/// "reached_end_time", "collision", "nonfinite_state", "step_too_small", "invalid_input",
/// "internal_error": the names written to results files.
const char* TrajectoryStatusName(TrajectoryStatus status);

/// Every status, in declaration order (for tables of allowed values).
inline constexpr TrajectoryStatus kAllTrajectoryStatuses[] = {
    TrajectoryStatus::kReachedEndTime, TrajectoryStatus::kCollision,    TrajectoryStatus::kNonfiniteState,
    TrajectoryStatus::kStepTooSmall,   TrajectoryStatus::kInvalidInput, TrajectoryStatus::kInternalError};

/// Whether the trajectory is an answer: it reached its end time or ended in a collision. Every
/// other status is a run that failed (it could not be set up, went non-finite, or the integrator
/// gave up), and its outcome is unknown.
bool IsFinished(TrajectoryStatus status);

/// When one ejector foot leaves its stroke, and the store's motion then. The two velocities of
/// the moment center differ once the store has pitched: along the carriage vertical (the store's
/// z axis at carriage, down, the direction foot travel is measured in) and along its body z axis.
struct FootStrokeEnd {
  bool reached = false;
  double t_s = 0.0;
  double w_vertical_mps = 0.0;  ///< along the carriage vertical, positive down
  double w_body_mps = 0.0;      ///< along the body z axis at t_s, positive down
  double q_radps = 0.0;         ///< pitch rate, positive nose up
};

/// Ejector end-of-stroke quantities (MIL-STD-2088 style): when the last foot leaves its stroke,
/// and each foot's own end of stroke.
struct EndOfStroke {
  bool reached = false;
  double t_s = 0.0;
  double w_mps = 0.0;     ///< velocity of the moment center normal to the store axis, positive down (body z)
  double q_radps = 0.0;   ///< pitch rate, positive nose up
  std::vector<FootStrokeEnd> feet;  ///< one per ejector foot, in the order of `/release/ejectors`
};

/// One output channel on the common time grid.
struct Channel {
  std::string name;  ///< e.g. "dzeta_m", "dtheta_deg", "CN"
  std::string unit;  ///< e.g. "m", "deg", "1"
  std::vector<double> values;
};

struct TimeHistory {
  std::vector<double> t_s;
  std::vector<Channel> channels;
  const Channel* Find(const std::string& name) const {
    for (const auto& channel : channels) {
      if (channel.name == name) return &channel;
    }
    return nullptr;
  }
};

/// Extremes over the trajectory (absolute values of signed quantities keep their sign).
struct TrajectoryMaxima {
  double max_abs_dtheta_rad = 0.0;
  double max_abs_dpsi_rad = 0.0;
  double max_abs_dphi_rad = 0.0;
  double max_abs_q_radps = 0.0;
  double max_abs_r_radps = 0.0;
};

/// Minimum distance from the released store to one component over the trajectory.
struct ComponentClearanceSummary {
  std::string name;  ///< "fuselage", "wing", a pylon ("P1", right-wing image "P1_image"), rack, store, "S2_fin1"
  std::string kind;  ///< "fuselage", "wing", "pylon", "rack", "store", "fin"
  bool evaluated = false;  ///< false if it never counted (excluded by the stroke rule throughout)
  double min_distance_m = std::numeric_limits<double>::infinity();
  double t_s = 0.0;
  std::array<double, 3> p_A_on_store_m{};      ///< aircraft frame A
  std::array<double, 3> p_A_on_component_m{};
};

/// Clearance of the trajectory (engine/clearance): minima refined between integrator steps,
/// contact, and the safe-separation verdict. The history's `nearest_component` channel holds
/// indices into `components` (-1: none counted).
struct ClearanceSummary {
  bool evaluated = false;  ///< false when the case has no clearance model
  double min_distance_m = std::numeric_limits<double>::infinity();
  double t_min_s = 0.0;
  std::string nearest_component;
  std::array<double, 3> p_A_on_store_m{};
  std::array<double, 3> p_A_on_component_m{};
  std::vector<ComponentClearanceSummary> components;
  bool collision = false;
  std::string collision_component;
  double collision_t_s = 0.0;
  clearance::SeparationVerdict verdict;
  long distance_evaluations = 0;  ///< store-to-component distance evaluations
};

/// The safe-separation verdict of one run. `kSafe` only when the criteria were evaluated on a
/// finished trajectory and all held.
enum class Verdict {
  kNone,          ///< a finished trajectory with nothing to clear (a store alone): no verdict
  kSafe,          ///< finished, and every criterion held
  kUnsafe,        ///< finished, and a criterion failed (SeparationVerdict::first_failed)
  kUndetermined,  ///< the run failed (IsFinished false): whatever the criteria said, unknown
};

/// "", "safe", "unsafe", "undetermined": the names written to results files and summaries.
const char* VerdictName(Verdict verdict);

struct TrajectoryResult;
/// The verdict of a result: undetermined for every failed run, whether or not it has a clearance
/// model; otherwise safe or unsafe from its criteria, or none without a clearance model.
Verdict VerdictOf(const TrajectoryResult& result);
/// The criterion that made a result unsafe; empty unless VerdictOf is kUnsafe (a failed run's
/// criteria were evaluated on a trajectory that did not finish and name nothing).
std::string FirstFailedCriterion(const TrajectoryResult& result);

struct TrajectoryResult {
  TrajectoryStatus status = TrajectoryStatus::kInternalError;
  std::string message;
  double t_end_s = 0.0;
  int derivative_evaluations = 0;
  int accepted_steps = 0;
  /// "direct" or "tabulated": how the AirframeFlow evaluated its field (AirframeFlow::Table());
  /// empty when the trajectory did not run.
  std::string field_evaluation;
  EndOfStroke end_of_stroke;
  TrajectoryMaxima maxima;
  ClearanceSummary clearance;
  TimeHistory history;
};

}  // namespace storesep::trajectory
