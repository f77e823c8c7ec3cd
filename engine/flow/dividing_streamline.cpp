#include "engine/flow/dividing_streamline.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>

#include <boost/math/tools/toms748_solve.hpp>

namespace storesep::flow {

double SourceStreamFunction(const Eigen::ArrayXd& stations_m, const Eigen::ArrayXd& strengths_m2, double s_m, double r_m) {
  const double r2 = r_m * r_m;
  double sources = 0.0;
  for (Eigen::Index k = 0; k < stations_m.size(); ++k) {
    const double c = s_m - stations_m(k);
    const double d = std::sqrt(c * c + r2);
    // Upstream of a source 1 + cos(theta) -> 0 by cancellation; the identity
    // 1 + c/d = r^2 / (d (d - c)) keeps full precision there.
    const double one_plus_cos = c >= 0.0 ? (d > 0.0 ? 1.0 + c / d : 1.0) : r2 / (d * (d - c));
    sources += strengths_m2(k) * one_plus_cos;
  }
  return 0.5 * r2 - sources / (4.0 * std::numbers::pi);
}

double DividingStreamlineRadius(const Eigen::ArrayXd& stations_m, const Eigen::ArrayXd& strengths_m2, double s_m,
                                double search_radius_m) {
  const auto psi = [&](double r) { return SourceStreamFunction(stations_m, strengths_m2, s_m, r); };
  // The outermost root is wanted (psi > 0 outside the body all the way to infinity), so scan
  // inwards: uniform steps first, then geometric steps to resolve thin noses and tails.
  constexpr int kUniformSteps = 150;
  constexpr int kGeometricSteps = 60;
  double r_hi = search_radius_m;
  double psi_hi = psi(r_hi);
  // A poor fit can bulge beyond the guess; psi grows like r^2 / 2, so doubling soon brackets it.
  for (int i = 0; i < 60 && psi_hi <= 0.0; ++i) psi_hi = psi(r_hi *= 2.0);
  if (psi_hi <= 0.0) return r_hi;
  const double step = r_hi / kUniformSteps;
  double r_lo = 0.0;
  double psi_lo = 0.0;
  bool bracketed = false;
  for (int i = kUniformSteps - 1; i >= 1 && !bracketed; --i) {
    r_lo = i * step;
    psi_lo = psi(r_lo);
    if (psi_lo <= 0.0) bracketed = true;
    else {
      r_hi = r_lo;
      psi_hi = psi_lo;
    }
  }
  for (int i = 1; i <= kGeometricSteps && !bracketed; ++i) {
    r_lo = r_hi * 0.7;
    psi_lo = psi(r_lo);
    if (psi_lo <= 0.0) bracketed = true;
    else {
      r_hi = r_lo;
      psi_hi = psi_lo;
    }
  }
  if (!bracketed) return 0.0;
  if (psi_lo == 0.0) return r_lo;
  std::uintmax_t max_iterations = 200;
  const auto [a, b] = boost::math::tools::toms748_solve(psi, r_lo, r_hi, psi_lo, psi_hi,
                                                        boost::math::tools::eps_tolerance<double>(40), max_iterations);
  return 0.5 * (a + b);
}

}  // namespace storesep::flow
