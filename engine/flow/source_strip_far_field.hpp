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
// A sharper bound for one rule (FarFieldRuleRelativeErrorBound) uses its actual moment errors.
// The degree-k term of the kernel is (1/k!) grad^(k+1)(1/|R|) contracted with s^(x)k, so the
// rule errs in it by (1/k!) grad^(k+1)(1/|R|) : E_k, E_k = int s^(x)k dA - sum_i w_i s_i^(x)k
// (zero for k <= D). Cauchy-Schwarz and ||grad^m(1/r)||_F = sqrt((2m - 1)!! m!) / r^(m+1) (the
// symmetric trace-free identity grad^m(1/r) = (-1)^m (2m - 1)!! <n^(x)m> / r^(m+1), with
// ||<n^(x)m>||^2 = m! / (2m - 1)!!) bound it by ||E_k||_F sqrt((2k + 1)!! (k + 1)!) / (k! r^(k+2)).
// ||E_k||_F is computed for D < k <= kMomentDegreeLimit (in-plane coordinates, exact moments from
// a Gauss rule exact to that degree); beyond it the generic per-degree term above is used. This
// is 10 to 200 times tighter than the generic bound (the Gauss rules miss far less than a whole
// moment of each degree), so the acceptance radii shrink by a third or more.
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
  double area_m2{0.0};              ///< A
  /// ||E_k||_F (m^(k+2)) for k = D + 1 .. kMomentDegreeLimit (header comment).
  std::vector<double> moment_error_norms;
  /// The same as dimensionless bound coefficients ||E_k||_F sqrt((2k + 1)!! (k + 1)!) / (k! A a^k),
  /// each capped at the generic 2 sqrt((k + 1)(k + 2)): the bound is sum_k coefficient_k t^k.
  std::vector<double> error_coefficients;
};

/// Highest degree whose rule moment errors are computed; the bound uses the generic term above it.
inline constexpr int kMomentDegreeLimit = 16;

/// The Gauss-Legendre product rule on the sheet's bilinear map from [-1, 1]^2 (q0 at (-1, -1),
/// q1 at (1, -1), q2 at (1, 1), q3 at (-1, 1)) with n points per direction (n >= 1), n + 1 along
/// a direction in which the Jacobian varies by more than 1e-12 of its mean: exact to D = 2n - 1
/// (D = 2n if it varies along both directions).
/// Throws std::invalid_argument if n < 1 or the quadrilateral is not convex.
SourceStripFarFieldRule MakeSourceStripFarFieldRule(const SourceStrip& strip, int points_per_direction);
/// The rules with 1 .. max_points_per_direction points per direction, sharing the exact moments.
std::vector<SourceStripFarFieldRule> MakeSourceStripFarFieldRules(const SourceStrip& strip, int max_points_per_direction);

/// Generic bound on |v_rule - v| / |v| for any rule exact to degree exact_degree with positive
/// weights, at t = a / r in [0, 1) (the header comment derives it). +infinity for t >= 1.
double FarFieldRelativeErrorBound(int exact_degree, double t);

/// The sharper bound on |v_rule - v| / |v| of this rule at t = a / r in [0, 1), from its moment
/// errors (header comment). Never above FarFieldRelativeErrorBound(rule.exact_degree, t).
double FarFieldRuleRelativeErrorBound(const SourceStripFarFieldRule& rule, double t);

/// The largest t = a / r at which FarFieldRelativeErrorBound(exact_degree, t) <= relative_tolerance
/// (> 0): field points farther than a / t from c may use any such rule.
double FarFieldAcceptanceRatio(int exact_degree, double relative_tolerance);

/// The same for FarFieldRuleRelativeErrorBound of one rule (at least FarFieldAcceptanceRatio of its degree).
double FarFieldAcceptanceRatio(const SourceStripFarFieldRule& rule, double relative_tolerance);

}  // namespace storesep::flow
