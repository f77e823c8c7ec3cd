#pragma once
// Stokes stream function of axial point sources in uniform axial flow, and the radius of the
// dividing streamline it implies (report 6.2: the fitted sources must "reproduce the shape").
// Coordinates are the body's own incompressible axis: s aft of the nose (the free stream flows
// towards +s), r the distance from the axis, both in metres.
//
// Thread safety: pure functions.

#include <Eigen/Core>

namespace storesep::flow {

/// Stokes stream function per unit free-stream speed (m^2) of a uniform stream along +s plus
/// point sources of strength Q_k (m^2 per unit speed) at stations s_k:
///   psi = r^2 / 2 - sum_k Q_k / (4 pi) (1 + cos theta_k),  cos theta_k = (s - s_k) / |p - p_k|,
/// with u_s = (1/r) dpsi/dr and u_r = -(1/r) dpsi/ds. psi = 0 on the axis upstream of all
/// sources, so the dividing streamline (the body surface) is psi = 0; far downstream it encloses
/// the area sum(Q_k) (open base: pi r_base^2).
double SourceStreamFunction(const Eigen::ArrayXd& stations_m, const Eigen::ArrayXd& strengths_m2, double s_m, double r_m);

/// Radius (m) of the outermost psi = 0 surface at station s_m, found by scanning down from
/// search_radius_m for a sign change and refining with Boost.Math's TOMS 748 to a relative
/// tolerance of about 1e-12. Returns 0 if psi > 0 down to the axis (the streamline has closed
/// upstream of s_m). Precondition: search_radius_m larger than the expected radius.
double DividingStreamlineRadius(const Eigen::ArrayXd& stations_m, const Eigen::ArrayXd& strengths_m2, double s_m,
                                double search_radius_m);

}  // namespace storesep::flow
