#pragma once
// Fin sample points (report eq 56) in the store loads frame S (x_s aft from the nose, y_s right,
// z_s up; report fig 8), and the spanwise quadrature they carry; lengths in metres.
//
// The report samples n equally spaced points per panel. Here the points are the nodes of the
// quadrature used for the span integrals of App. I (eq I-13, I-18, I-30, I-52): Gauss-Legendre
// in the angle tau of y = a + (s - a)(1 - cos tau)/2. The slender loadings vanish like
// sqrt(s - y) at the tip, which this change of variable makes analytic; the rolling loadings
// behave like (y - a)^2 log(y - a) at the junction, which becomes tau^5 log tau. The force
// integrals then converge geometrically and the rolling ones like n^-12.
//
// Thread safety: pure functions.

#include <Eigen/Core>

#include "engine/common/vector_types.hpp"
#include "engine/geometry/store_description.hpp"

namespace storesep::loads {

/// Nodes y (m, increasing, inside (a, s)) and weights (m) of the span rule
/// int_a^s f(y) dy ~= sum weight_i f(y_i).
struct SpanQuadrature {
  Eigen::ArrayXd y_m;
  Eigen::ArrayXd weight_m;
};

/// The span rule above with n >= 1 points. Throws std::invalid_argument unless
/// 0 <= body_radius_m < semispan_m and 1 <= n <= kMaxPointsPerFin.
SpanQuadrature MakeSpanQuadrature(double body_radius_m, double semispan_m, int points_per_fin);

inline constexpr int kMaxPointsPerFin = 256;

/// Number of sample points: one on the store axis, then n per fin (two fins planar, four
/// cruciform).
Eigen::Index FinSampleCount(geometry::EmpennageLayout layout, int points_per_fin);

/// Sample points of report eq 56 in S, at x_s = fins.station_aft_of_nose_m (the quarter chord of
/// the mean aerodynamic chord). Order, with y_i the span nodes of MakeSpanQuadrature:
///   [0]                axis point (y_f, z_f) = (0, 0): the body's cross flow W_o, V_o of
///                      eq I-16 and I-20 (Beskin upwash) is taken there;
///   [1 + i]            F1, right panel,       (y_f, z_f) = ( y_i, 0);
///   [1 + n + i]        F2, left panel,        (y_f, z_f) = (-y_i, 0);
///   [1 + 2n + i]       F3, lower panel,       (y_f, z_f) = (0, -y_i)   (cruciform only);
///   [1 + 3n + i]       F4, upper panel,       (y_f, z_f) = (0,  y_i)   (cruciform only).
/// The fin frame F is S rolled by phi_f, positive right wing down (report fig 10): y_f points
/// along (y_s, z_s) = (cos phi_f, -sin phi_f) and z_f along (sin phi_f, cos phi_f). fin_roll_rad
/// is phi_f (normally fins.roll_rad). Throws as MakeSpanQuadrature.
Vec3Batch CalcFinSamplePoints_S(const geometry::EmpennageDescription& fins, double fin_roll_rad,
                                int points_per_fin);

}  // namespace storesep::loads
