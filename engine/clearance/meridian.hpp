#pragma once
// The meridian of a body of revolution in its (s, r) half-plane (s aft of the body's nose along
// the axis, r from the axis; metres), as a polyline fine enough to start an exact projection on
// the profile r(s), closed by the nose and base discs so that it bounds a solid.
//
// Thread safety: immutable after construction.

#include <memory>
#include <vector>

#include "engine/geometry/body_profile.hpp"

namespace storesep::clearance {

/// Nearest point of the meridian to (s, rho) and the signed distance (negative inside the body).
struct MeridianPoint {
  double signed_distance_m;
  double s_m;
  double r_m;
};

class Meridian {
 public:
  /// `chord_tolerance_m` bounds the gap between the polyline and r(s) before the projection on
  /// the profile; `max_spacing_m` bounds the polyline's station spacing (0: none).
  Meridian(const geometry::BodyProfileSpec& spec, double chord_tolerance_m, double max_spacing_m = 0.0);

  /// Nearest point of the surface (profile, nose disc, base disc) to (s_m, rho_m >= 0). On the
  /// profile, the polyline's nearest point seeds a one-dimensional minimisation on r(s) itself,
  /// so the result is exact to rounding where r(s) is smooth.
  MeridianPoint Closest(double s_m, double rho_m) const;
  bool Contains(double s_m, double rho_m) const;

  double Length() const { return length_m_; }
  double MaxRadius() const { return max_radius_m_; }
  double Radius(double s_m) const { return profile_->Radius(s_m); }
  /// The polyline stations (increasing, from 0 to Length()).
  const std::vector<double>& Stations() const { return s_; }
  const std::vector<double>& StationRadii() const { return r_; }

 private:
  // BodyProfile holds pointers into its own spec, so it lives at a fixed address.
  std::shared_ptr<const geometry::BodyProfile> profile_;
  std::vector<double> s_;
  std::vector<double> r_;
  double chord_tolerance_m_;
  std::vector<char> curved_;  // per polyline interval: the profile is not straight there
  double length_m_;
  double max_radius_m_;
};

}  // namespace storesep::clearance
