#pragma once
// A whole configuration as plain data (report 6.2's input list), SI units, radians. Produced by
// LoadConfiguration (config_reader.hpp) or ParseConfiguration (config_document.hpp); no JSON types
// appear here.

#include <cmath>
#include <charconv>
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/common/units.hpp"
#include "engine/config/clearance_settings.hpp"
#include "engine/geometry/airframe_description.hpp"

namespace storesep::config {

/// What to do with a case whose flow is supercritical somewhere on the airframe (peak local Mach
/// number above 1, flow::CalcPeakLocalMach): the method is valid only below the critical Mach
/// number (report section 3). `/flight/above_critical`: "warn" (default) or "refuse".
enum class AboveCritical { kWarn, kRefuse };

/// Aircraft flight condition (report 6.2 item 1). Density and speed come from the 1976 standard
/// atmosphere at altitude_m unless given explicitly.
struct FlightCondition {
  double mach = 0.0;
  double altitude_m = 0.0;
  double alpha_rad = 0.0;            ///< aircraft angle of attack α_f
  double flight_path_rad = 0.0;      ///< flight-path angle γ, positive climbing
  double sideslip_rad = 0.0;         ///< sideslip β, positive with the wind from the right (frames.md)
  std::optional<double> density_kgpm3;
  std::optional<double> velocity_mps;  ///< true airspeed; default mach times the speed of sound
  AboveCritical above_critical = AboveCritical::kWarn;
  /// Manoeuvring release (engine/dynamics/DERIVATION.md, "Manoeuvring aircraft"). Load factor n
  /// along the aircraft's lift axis (normal to the flight path in the plane of symmetry); absent:
  /// cos γ, or the steady value cos γ + V q_a / g when only the pitch rate is given.
  std::optional<double> load_factor;
  /// Aircraft pitch rate q_a about η through the rotation center, rad/s, positive nose up;
  /// absent: the steady pull-up value g (n - cos γ) / V (0 when n is absent too).
  std::optional<double> pitch_rate_radps;
  /// Aircraft roll rate p_a about the flight path (stability x axis, (cos α, 0, sin α) in A)
  /// through the rotation center, rad/s, positive right wing down; absent: 0.
  std::optional<double> roll_rate_radps;
  /// The point of A the aircraft rotates about (its CG), m, in A; required when a rate is non-zero.
  std::optional<Vec3> rotation_center_A_m;
};

/// The direction an ejector foot's force keeps while the foot strokes (`/release/ejectors/*/direction`).
enum class EjectorDirection {
  kBody,  ///< "body": turns with the store (its body y-z plane; today's model, the default)
  kRack,  ///< "rack": fixed in the rack, i.e. the store's carriage frame (the aircraft frame A)
};

/// A force at one ejector foot until the foot point has travelled its stroke along the force's
/// direction at release: constant, tabulated against stroke, or tabulated against the time since the
/// foot started (a cartridge pressure trace). The foot point lies on the store axis at
/// x_aft_of_nose, shifted by lateral_offset along the rack's y (right); the force direction is the
/// rack's (carriage body) z axis rotated by cant_deg in the y-z plane, positive pushing the store to
/// the right: d = (0, sin cant, cos cant) in the rack frame.
struct EjectorFoot {
  double x_aft_of_nose_m = 0.0;
  double lateral_offset_m = 0.0;
  double cant_rad = 0.0;
  EjectorDirection direction = EjectorDirection::kBody;
  double stroke_m = 0.0;
  double delay_s = 0.0;  ///< the foot starts pushing this long after release
  std::optional<double> force_N;
  std::vector<double> table_stroke_m;
  std::vector<double> table_force_N;
  std::vector<double> time_table_s;        ///< from the foot's start
  std::vector<double> time_table_force_N;
};

/// The most ejector feet a release may have (`/release/ejectors`); a study table has columns for
/// each of them.
inline constexpr std::size_t kMaxEjectorFeet = 8;

/// Which store is released and how (report 6.2: initial velocity normal to the store axis in the
/// vertical plane and initial pitch rate; issue 16 adds a lateral velocity, yaw and roll rates and a
/// hook delay), plus the ejector model.
struct ReleaseDescription {
  std::string store;
  double ejection_velocity_mps = 0.0;  ///< downward, normal to the store axis
  double ejection_pitch_rate_radps = 0.0;  ///< positive nose up
  double lateral_velocity_mps = 0.0;   ///< along the store's body y at carriage, positive right
  double yaw_rate_radps = 0.0;         ///< body z component, positive nose right
  double roll_rate_radps = 0.0;        ///< body x component, positive right wing down
  double initial_drop_m = 0.0;         ///< displacement below the carriage position at t = 0
  /// The store stays on its hooks, captive to the aircraft, until this time; the feet push already.
  double hook_delay_s = 0.0;
  std::vector<EjectorFoot> ejectors;
};

/// Most output samples one run may ask for, end_time_s / output_interval_s + 1 (issue 14: an
/// interval of 1e-9 s grew a run past 4.8 GB). 10^6 samples of the history's channels are a few
/// hundred MB; a study's common time grid is bounded the same way (sweep/planner.cpp).
inline constexpr std::size_t kMaxOutputSamples = 1'000'000;

/// Output samples of the grid t_k = k interval_s on [0, end_time_s] (as trajectory::Simulate
/// counts them); a double so that an absurd ratio is compared, never cast.
inline double OutputSampleCount(double end_time_s, double interval_s) {
  return std::floor(end_time_s / interval_s + 1e-9) + 1.0;
}

/// A count held as a double, for a message: exact digits while it is short, else 6 significant.
inline std::string CountText(double count) {
  if (count < 1e15) return std::to_string(static_cast<long long>(count));
  char text[32];
  char* end = std::to_chars(text, text + sizeof text, count, std::chars_format::general, 6).ptr;
  return std::string(text, static_cast<std::size_t>(end - text));
}

/// The `/trajectory` object's "mode": "free_flight" or "captive".
enum class TrajectoryMode { kFreeFlight, kCaptive };

/// The `/trajectory` object's "field_evaluation": "direct", "tabulated" or "auto"
/// (flow::FieldEvaluation, engine/flow/airframe_flow.hpp).
enum class FieldEvaluationMode { kDirect, kTabulated, kAuto };

/// The `/trajectory` object: options of report 6.2 and integration settings (engine/assembly
/// turns them into trajectory::TrajectoryOptions and trajectory::IntegrationOptions).
struct TrajectorySettings {
  TrajectoryMode mode = TrajectoryMode::kFreeFlight;
  FieldEvaluationMode field_evaluation = FieldEvaluationMode::kDirect;
  bool damping = true;
  bool rolling_moment = true;
  double end_time_s = 1.0;
  double output_interval_s = 0.01;
  double relative_tolerance = 1e-8;
  double absolute_tolerance = 1e-10;  ///< on the SI state (m, m/s, rad/s, quaternion)
  int body_stations = 20;              ///< axial stations for the body loads (report 2: about 20)
};

struct Configuration {
  std::string name;
  std::string description;
  units::UnitSystem units = units::UnitSystem::kSI;
  FlightCondition flight;
  geometry::AirframeDescription airframe;
  std::optional<ReleaseDescription> release;
  TrajectorySettings trajectory;
  ClearanceSettings clearance;  ///< `/clearance`: contact margin, stroke exclusion, fin thickness, criteria
};

}  // namespace storesep::config
