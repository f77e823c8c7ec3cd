#pragma once
// Unit conversion factors to SI. The engine is SI throughout; these are used only at the edges
// (config parsing, user-facing output).

#include <numbers>

namespace storesep::units {

inline constexpr double kMetresPerFoot = 0.3048;                  // exact (1959 international foot)
inline constexpr double kKilogramsPerSlug = 14.593902937206364;   // lbf s^2/ft with g0 = 9.80665 m/s^2
inline constexpr double kNewtonsPerPoundForce = 4.4482216152605;  // exact
inline constexpr double kStandardGravity_mps2 = 9.80665;          // exact
inline constexpr double kRadiansPerDegree = std::numbers::pi / 180.0;

constexpr double DegreesToRadians(double angle_deg) { return angle_deg * kRadiansPerDegree; }
constexpr double RadiansToDegrees(double angle_rad) { return angle_rad / kRadiansPerDegree; }

/// Unit system of a config file's dimensional values (angles are always in degrees, times in seconds).
enum class UnitSystem { kSI, kUS };

/// Factors converting a value in a file's unit system to SI, per physical dimension.
struct ToSI {
  double length;
  double mass;
  double force;
  double density;
  double inertia;
  double velocity;

  static constexpr ToSI For(UnitSystem system) {
    if (system == UnitSystem::kSI) return {1.0, 1.0, 1.0, 1.0, 1.0, 1.0};
    const double ft = kMetresPerFoot;
    return {ft, kKilogramsPerSlug, kNewtonsPerPoundForce, kKilogramsPerSlug / (ft * ft * ft),
            kKilogramsPerSlug * ft * ft, ft};
  }
};

}  // namespace storesep::units
