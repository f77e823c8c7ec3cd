#pragma once
// Far-field rule for one uniform source sheet (source_strip.hpp): the sheet replaced by a product
// of Gauss-Legendre point sources on its bilinear parametrisation, and a rigorous bound on the error
// that makes. Positions in the incompressible aircraft frame I (frames.md; metres).
//
// Why point sources and not a centroid multipole: the wing strips are trapezoids (the wing
// tapers), so their third moments do not vanish and monopole + quadrupole is only O((a/r)^3);
// a Gauss product rule matches every moment up to its exactness degree D whatever the shape, and
// its points feed the same branch-free kernel as the body point sources.
//
// The bound. Let c be the vertex centroid, a = max |q - c| over the sheet, r = |p - c| > a and
// t = a / r. The kernel (p - q)/|p - q|^3 = grad_s 1/|R - s| (R = p - c, s = q - c) expands in
// solid harmonics h_m(s) = |s|^m P_m(cos gamma); with P_m^2 + (1 - x^2) P_m'^2 / (m (m + 1)) <= 1
// on [-1, 1] (its derivative is 2 x P_m'^2 / (m (m + 1))) the degree-n term is at most
// sqrt((n + 1)(n + 2)) |s|^n / r^(n+2). A rule with positive weights summing to the area A that
// integrates every polynomial of degree <= D exactly therefore errs by at most
//   |v_rule - v| <= sigma / (4 pi) * 2 A / r^2 * sum_{n > D} sqrt((n + 1)(n + 2)) t^n,
// while |v| >= sigma / (4 pi) * A (r - a) / (r + a)^3 (every element pushes outward along R by at
// least (r - a) / (r + a)^3 per unit area). Their ratio is FarFieldRelativeErrorBound.
// Exactness: a polynomial of degree k in position is of degree <= k in each parameter of the
// bilinear map, and the Jacobian is linear in each (constant on a parallelogram; on the wing's
// trapezoids it varies spanwise only). n Gauss points per direction, n + 1 along a direction in
// which the Jacobian varies, therefore integrate every polynomial of degree <= D = 2n - 1 (2n
// when it varies along both).
//
// Thread safety: pure functions; concurrent calls are safe.

#include <vector>

#include "engine/common/vector_types.hpp"
#include "engine/flow/source_strip.hpp"

namespace storesep::flow {

/// The point sources that stand in for one sheet far from it.
struct SourceStripFarFieldRule {
  std::vector<Vec3> points_I;       ///< Gauss points on the sheet (m)
  std::vector<double> weights_m2;   ///< their areas (m^2, positive, summing to the sheet's area)
  Vec3 center_I{Vec3::Zero()};      ///< c: mean of the four vertices (m)
  double radius_m{0.0};             ///< a: largest vertex distance from c (m); the sheet lies within it
  int exact_degree{0};              ///< D: every polynomial of degree <= D is integrated exactly
};

/// The Gauss-Legendre product rule on the sheet's bilinear map from [-1, 1]^2 (q0 at (-1, -1),
/// q1 at (1, -1), q2 at (1, 1), q3 at (-1, 1)) with n points per direction (n >= 1), n + 1 along
/// a direction in which the Jacobian varies by more than 1e-12 of its mean: exact to D = 2n - 1
/// (D = 2n if it varies along both directions).
/// Throws std::invalid_argument if n < 1 or the quadrilateral is not convex.
SourceStripFarFieldRule MakeSourceStripFarFieldRule(const SourceStrip& strip, int points_per_direction);

/// Bound on |v_rule - v| / |v| for a rule exact to degree exact_degree, at t = a / r in [0, 1)
/// (the header comment derives it). Returns +infinity for t >= 1.
double FarFieldRelativeErrorBound(int exact_degree, double t);

/// The largest t = a / r at which FarFieldRelativeErrorBound(exact_degree, t) <= relative_tolerance
/// (> 0): field points farther than a / t from c may use the rule.
double FarFieldAcceptanceRatio(int exact_degree, double relative_tolerance);

}  // namespace storesep::flow
