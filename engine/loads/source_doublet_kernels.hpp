#pragma once
// Velocities induced at a point (x, r, theta) by singularities on a body axis (report App. III,
// eq III-13, III-16, III-20, III-22, III-24 corrected, III-26), in the body's cylindrical frame:
// x along the axis (store loads frame S: aft from the nose), r from the axis, theta from y_s
// towards z_s (so y = r cos theta, z = r sin theta). All per unit strength; lengths in m.
//
// Thread safety: pure inline functions.

#include <cmath>
#include <numbers>

namespace storesep::loads {

/// Axial and radial velocity components (dimensionless per unit strength and free-stream speed
/// when strengths are per unit speed). For a doublet they are the coefficients of sin theta
/// (vertical doublet, upwash problem) or cos theta (horizontal doublet, sidewash problem).
struct AxialRadialVelocity {
  double u_x = 0.0;
  double u_r = 0.0;
};

/// Point source of strength Q (m^3/s per unit speed: m^2) at station xi (report eq III-16):
/// phi = -Q / (4 pi d), d^2 = (x - xi)^2 + r^2.
inline AxialRadialVelocity PointSourceVelocity(double x, double r, double xi) {
  const double s = x - xi;
  const double d2 = s * s + r * r;
  const double f = 1.0 / (4.0 * std::numbers::pi * d2 * std::sqrt(d2));
  return {s * f, r * f};
}

/// Point doublet of strength mu (m^4/s per unit speed: m^3) at station xi with its axis along
/// -z (the report's "vertical doublet opposing the upwash"):
///   phi = mu r sin(theta) / (4 pi d^3).
/// Report eq III-24 as printed has r cos(theta) in phi, d^5 in the first term of u_r and mixes
/// mu and mu_W; differentiating this phi gives what III-26 prints:
///   u_r = sin(theta) mu (1/d^3 - 3 r^2/d^5) / (4 pi),   u_x = -3 sin(theta) mu (x - xi) r / (4 pi d^5),
///   u_theta = cos(theta) mu / (4 pi d^3).
/// Returned: the coefficients of sin(theta) in u_x, u_r (u_theta never enters the force
/// integrals III-30, since V_theta^2 has no first harmonic).
inline AxialRadialVelocity PointDoubletVelocity(double x, double r, double xi) {
  const double s = x - xi;
  const double d2 = s * s + r * r;
  const double inv_d5 = 1.0 / (4.0 * std::numbers::pi * d2 * d2 * std::sqrt(d2));
  return {-3.0 * s * r * inv_d5, (s * s - 2.0 * r * r) * inv_d5};
}

/// Uniform line doublet of strength m per unit length (m^2/s per unit speed: m^2) from xi0 to
/// +infinity, axis along -z: phi = sin(theta) m (1 - sigma/D) / (4 pi r), sigma = xi0 - x,
/// D^2 = sigma^2 + r^2 (the integral of PointDoubletVelocity's phi). Far downstream it is the
/// two-dimensional doublet m sin(theta) / (2 pi r) of a circular cylinder in crossflow
/// (m = 2 pi a^2 W): it closes the open-base wake of report 4.1. Coefficients of sin(theta).
inline AxialRadialVelocity SemiInfiniteLineDoubletVelocity(double x, double r, double xi0) {
  const double sigma = xi0 - x;
  const double d = std::sqrt(sigma * sigma + r * r);
  const double inv_d3 = 1.0 / (d * d * d);
  // 1 - sigma/D cancels ahead of the line (sigma >> r); r^2 / (D (D + sigma)) is the same number.
  const double one_minus = sigma > 0.0 ? r * r / (d * (d + sigma)) : 1.0 - sigma / d;
  constexpr double k = 1.0 / (4.0 * std::numbers::pi);
  return {k * r * inv_d3, k * (sigma * inv_d3 - one_minus / (r * r))};
}

}  // namespace storesep::loads
