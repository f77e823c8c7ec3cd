#include "engine/loads/empennage_span_loading.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "engine/loads/elliptic_near_unit_modulus.hpp"

namespace storesep::loads {
namespace {

constexpr double kPi = std::numbers::pi;

// (s^2 - y^2)(1 - a^4 / (s^2 y^2)) in factored form: both factors vanish at an end of the panel
// (tip, and y = a^2/s inside the body), and forming them as differences of products keeps their
// digits there.
double TipRootFactor(double y, double a, double s) {
  const double a2 = a * a;
  return (s - y) * (s + y) * ((s * y - a2) * (s * y + a2)) / (s * s * y * y);
}

}  // namespace

double SlenderLiftSpanLoading(double y_m, double body_radius_m, double semispan_m) {
  const double y = y_m, a = body_radius_m, s = semispan_m;
  if (a == 0.0) return 4.0 * std::sqrt(std::max(0.0, (s - y) * (s + y)));
  return 4.0 * std::sqrt(std::max(0.0, TipRootFactor(y, a, s)));
}

double PlanarRollSpanLoading(double y_m, double body_radius_m, double semispan_m) {
  const double y = y_m, a = body_radius_m, s = semispan_m;
  if (a == 0.0) return 2.0 * y * std::sqrt(std::max(0.0, (s - y) * (s + y)));
  const double a2 = a * a;
  const double carry_over = 1.0 + (2.0 / kPi) * std::acos(2.0 * a * s / (s * s + a2));
  const double panel = carry_over * (y + a2 / y) * std::sqrt(std::max(0.0, TipRootFactor(y, a, s)));
  // (y - a^2/y)^2 arcosh(...) -> 0 like (y - a)^2 log(y - a) at the junction.
  const double y_minus = (y - a) * (y + a) / y;
  if (y_minus <= 0.0) return panel;
  // arcosh(1 + e) with e formed exactly; the printed argument minus 1 cancels near the tip.
  const double e = 2.0 * a2 * (s - y) * (s + y) / ((y - a) * (y + a) * (s * s + a2));
  const double arcosh = std::log1p(e + std::sqrt(e * (e + 2.0)));
  return panel + (2.0 / kPi) * y_minus * y_minus * arcosh;
}

double CruciformRollSpanLoading(double y_m, double body_radius_m, double semispan_m) {
  const double y = y_m, a = body_radius_m, s = semispan_m;
  const double a4 = a * a * a * a;
  const double four_r2 = s * s + a4 / (s * s);  // 4 R^2, eq I-39
  const double cos_2gamma = 2.0 * a * a / four_r2;  // eq I-41; also k1' of eq I-42
  if (cos_2gamma * cos_2gamma < std::numeric_limits<double>::min()) {
    // Vanishing body, k1 = 1: the K(k1) terms cancel and both brackets tend to
    // cos 2theta artanh(sin 2theta); the a-dependence dropped is below a/s = 1e-150.
    const double c = (y / s) * (y / s);
    if (c == 0.0) return 0.0;
    const double sin_2theta = std::sqrt(std::max(0.0, (1.0 - c) * (1.0 + c)));
    return (4.0 / kPi) * four_r2 * c * std::log((1.0 + sin_2theta) / c);
  }
  const double c = (y * y + a4 / (y * y)) / four_r2;  // cos 2theta, eq I-40
  const double cg = cos_2gamma;
  const double sg = std::sqrt((1.0 - cg) * (1.0 + cg));  // k1 = sin 2gamma
  const double one_minus_c = std::max(0.0, TipRootFactor(y, a, s)) / four_r2;
  const double st = std::sqrt(one_minus_c * (1.0 + c));  // sin 2theta
  const double y_minus = (y - a) * (y + a) / y;
  const double d = y_minus * y_minus / four_r2;  // cos 2theta - cos 2gamma, exact
  // First bracket of eq I-38 with both artanh written through d: the junction (d = 0) leaves
  // -cos 2gamma log cos 2gamma (eq I-50) and no 0 * infinity.
  const double bracket_log = d > 0.0 ? 0.5 * d * std::log(d * (c + cg)) : 0.0;
  const double t1 = c * std::log(sg + st) - cg * std::log(c * sg + st * cg) - bracket_log;
  // A1 = arcsin(sin 2theta / sin 2gamma), eq I-44; cos A1 from d so that it is exact at y -> a.
  const double sin_a1 = std::min(1.0, st / sg);
  const double cos_a1 = std::sqrt(d * (c + cg)) / sg;
  const double k = EllipticKFromComplement(cg);
  const double kz = KTimesJacobiZetaFromComplement(sin_a1, cos_a1, cg);
  const double t2 = k * 2.0 * st * c - 2.0 * sg * cos_a1 * kz;  // sin 4theta = 2 sin 2theta cos 2theta
  // 8 R^2 / pi = 2 (4R^2) / pi and 4 R^2 / pi.
  return four_r2 / kPi * (2.0 * t1 + t2);
}

}  // namespace storesep::loads
