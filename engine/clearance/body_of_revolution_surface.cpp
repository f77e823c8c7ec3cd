#include "engine/clearance/body_of_revolution_surface.hpp"

#include <cmath>

namespace storesep::clearance {
namespace {

// The polyline only seeds the projection on r(s); its chord error sets how well that seed lies
// in the right basin, not the accuracy of the result.
constexpr double kChordTolerance_m = 2e-5;

}  // namespace

Vec3 AnyNormalTo(const Vec3& axis) {
  const Vec3 trial = std::abs(axis.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
  return axis.cross(trial).normalized();
}

BodyOfRevolutionSurface::BodyOfRevolutionSurface(const geometry::BodyProfileSpec& profile, const Vec3& p_A_nose_A,
                                                 const Vec3& aft_axis_A)
    : meridian_(profile, kChordTolerance_m), p_A_nose_A_(p_A_nose_A), aft_axis_A_(aft_axis_A.normalized()) {
  // The body lies within a cylinder of its maximum radius about the axis segment.
  const Vec3 tail_A = p_A_nose_A_ + meridian_.Length() * aft_axis_A_;
  for (int k = 0; k < 3; ++k) {
    const double e = aft_axis_A_[k];
    const double half_width = meridian_.MaxRadius() * std::sqrt(std::max(0.0, 1.0 - e * e));
    bounds_.min_A[k] = std::min(p_A_nose_A_[k], tail_A[k]) - half_width;
    bounds_.max_A[k] = std::max(p_A_nose_A_[k], tail_A[k]) + half_width;
  }
}

SurfacePoint BodyOfRevolutionSurface::Closest(const Vec3& p_A) const {
  const Vec3 from_nose_A = p_A - p_A_nose_A_;
  const double s = from_nose_A.dot(aft_axis_A_);
  const Vec3 radial_A = from_nose_A - s * aft_axis_A_;
  const double rho = radial_A.norm();
  const Vec3 radial_unit_A = rho > 1e-300 ? Vec3(radial_A / rho) : AnyNormalTo(aft_axis_A_);
  const MeridianPoint nearest = meridian_.Closest(s, rho);
  return {nearest.signed_distance_m, p_A_nose_A_ + nearest.s_m * aft_axis_A_ + nearest.r_m * radial_unit_A};
}

}  // namespace storesep::clearance
