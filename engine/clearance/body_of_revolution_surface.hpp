#pragma once
// A body of revolution (fuselage, rack, carried store) placed in the aircraft frame A, SI units:
// exact distance from a point, computed in the body's (axial, radial) half-plane.
//
// Thread safety: immutable after construction; concurrent queries are safe.

#include "engine/clearance/meridian.hpp"
#include "engine/clearance/surface_point.hpp"
#include "engine/geometry/aircraft_description.hpp"

namespace storesep::clearance {

class BodyOfRevolutionSurface final : public ClearanceSurface {
 public:
  /// `aft_axis_A`: unit vector from the nose towards the tail. An open base (report 4.1: the
  /// source model's wake) is closed by a flat disc here: the wake is not solid.
  BodyOfRevolutionSurface(const geometry::BodyProfileSpec& profile, const Vec3& p_A_nose_A, const Vec3& aft_axis_A);
  BodyOfRevolutionSurface(const geometry::BodyProfileSpec& profile, const geometry::BodyPlacement& placement)
      : BodyOfRevolutionSurface(profile, placement.p_A_nose_A, placement.AftAxis_A()) {}

  SurfacePoint Closest(const Vec3& p_A) const override;
  const Aabb& Bounds() const override { return bounds_; }

  const Vec3& Nose_A() const { return p_A_nose_A_; }
  const Vec3& AftAxis_A() const { return aft_axis_A_; }
  const Meridian& Shape() const { return meridian_; }

 private:
  Meridian meridian_;
  Vec3 p_A_nose_A_;
  Vec3 aft_axis_A_;
  Aabb bounds_;
};

/// A unit vector normal to `axis` (any, stable).
Vec3 AnyNormalTo(const Vec3& axis);

}  // namespace storesep::clearance
