#pragma once
// Shared fixtures for the empennage tests: fin descriptions, references and analytic flow
// fields in the store loads frame S (x_s aft, y_s right, z_s up), velocities per unit V_inf,s.

#include <cmath>
#include <numbers>

#include <Eigen/Core>

#include "engine/common/vector_types.hpp"
#include "engine/geometry/store_description.hpp"
#include "engine/loads/fin_lift_slope.hpp"
#include "engine/loads/load_coefficients.hpp"

namespace storesep::loads::testing {

inline geometry::EmpennageDescription MakeFins(geometry::EmpennageLayout layout, double body_radius_m,
                                               double semispan_m, double roll_rad = 0.0,
                                               double station_m = 3.0) {
  geometry::EmpennageDescription fins;
  fins.layout = layout;
  fins.body_radius_m = body_radius_m;
  fins.semispan_m = semispan_m;
  fins.roll_rad = roll_rad;
  fins.station_aft_of_nose_m = station_m;
  return fins;
}

/// References of a store with a_max = 0.2 m and the moment center 1.2 m aft of the nose.
inline ReferenceGeometry MakeReference(double a_max_m = 0.2, double moment_center_m = 1.2) {
  return {std::numbers::pi * a_max_m * a_max_m, 2.0 * a_max_m, moment_center_m};
}

/// The slope that makes lambda_H = 1 (eq I-12): the slender-body value on the panel-pair area.
inline FinLiftSlope SlenderSlope(double body_radius_m, double semispan_m) {
  const double b = semispan_m - body_radius_m;
  return {2.0 * std::numbers::pi * b * b, 1.0};
}

/// V_s, W_s of a field given as a function of position in S.
template <class Field>
void EvaluateField(const Vec3Batch& p_S, Field field, Eigen::ArrayXd& v_s, Eigen::ArrayXd& w_s) {
  v_s.resize(p_S.size());
  w_s.resize(p_S.size());
  for (Eigen::Index k = 0; k < p_S.size(); ++k) {
    const Eigen::Vector2d vw = field(p_S(k));
    v_s(k) = vw.x();
    w_s(k) = vw.y();
  }
}

/// A smooth nonuniform field with no symmetry: a line vortex outside the fins plus shear.
inline Eigen::Vector2d GeneralField(const Vec3& p_S) {
  const double y = p_S.y(), z = p_S.z();
  const double dy = y - 0.9, dz = z + 1.3;  // vortex core well outside the tail
  const double r2 = dy * dy + dz * dz;
  const double gamma = 0.3;
  const double v = 0.02 + 0.05 * z - 0.03 * y * y - gamma * dz / r2;
  const double w = 0.04 + 0.07 * y + 0.02 * z * y + gamma * dy / r2;
  return {v, w};
}

/// A field mirror-symmetric about the x_s-z_s plane: V odd and W even in y_s.
inline Eigen::Vector2d MirrorSymmetricField(const Vec3& p_S) {
  const double y = p_S.y(), z = p_S.z();
  const double v = 0.03 * y + 0.05 * y * z - 0.02 * y * y * y;
  const double w = 0.05 + 0.04 * y * y - 0.03 * z + 0.01 * z * z * std::cos(y);
  return {v, w};
}

}  // namespace storesep::loads::testing
