#include "engine/loads/empennage_sampling.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace storesep::loads {
namespace {

constexpr double kPi = std::numbers::pi;

// Gauss-Legendre nodes (increasing) and weights on [-1, 1] by Newton iteration on P_n.
void GaussLegendre(int n, Eigen::ArrayXd& x, Eigen::ArrayXd& w) {
  x.resize(n);
  w.resize(n);
  for (int i = 0; i < n; ++i) {
    double z = std::cos(kPi * (i + 0.75) / (n + 0.5));
    double dp = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = z;
      for (int j = 2; j <= n; ++j) {
        const double p2 = ((2.0 * j - 1.0) * z * p1 - (j - 1.0) * p0) / j;
        p0 = p1;
        p1 = p2;
      }
      const double pn = n == 1 ? z : p1;
      const double pn_1 = n == 1 ? 1.0 : p0;
      dp = n * (z * pn - pn_1) / (z * z - 1.0);
      const double step = pn / dp;
      z -= step;
      if (std::abs(step) < 1e-16) break;
    }
    x(n - 1 - i) = z;
    w(n - 1 - i) = 2.0 / ((1.0 - z * z) * dp * dp);
  }
}

void CheckSpan(double a, double s, int n) {
  if (!(a >= 0.0 && s > a)) throw std::invalid_argument("empennage: need 0 <= body radius < semispan");
  if (n < 1 || n > kMaxPointsPerFin) {
    throw std::invalid_argument("empennage: points per fin must lie in [1, " + std::to_string(kMaxPointsPerFin) +
                                "], got " + std::to_string(n));
  }
}

}  // namespace

SpanQuadrature MakeSpanQuadrature(double body_radius_m, double semispan_m, int points_per_fin) {
  CheckSpan(body_radius_m, semispan_m, points_per_fin);
  const double a = body_radius_m, s = semispan_m;
  Eigen::ArrayXd x, w;
  GaussLegendre(points_per_fin, x, w);
  SpanQuadrature rule{Eigen::ArrayXd(points_per_fin), Eigen::ArrayXd(points_per_fin)};
  for (int i = 0; i < points_per_fin; ++i) {
    const double tau = 0.5 * kPi * (x(i) + 1.0);
    const double half = std::sin(0.5 * tau);
    rule.y_m(i) = a + (s - a) * half * half;
    rule.weight_m(i) = w(i) * (0.5 * kPi) * 0.5 * (s - a) * std::sin(tau);
  }
  return rule;
}

Eigen::Index FinSampleCount(geometry::EmpennageLayout layout, int points_per_fin) {
  const int fins = layout == geometry::EmpennageLayout::kCruciform ? 4 : 2;
  return 1 + static_cast<Eigen::Index>(fins) * points_per_fin;
}

Vec3Batch CalcFinSamplePoints_S(const geometry::EmpennageDescription& fins, double fin_roll_rad,
                                int points_per_fin) {
  const SpanQuadrature rule = MakeSpanQuadrature(fins.body_radius_m, fins.semispan_m, points_per_fin);
  const int n = points_per_fin;
  Vec3Batch p_S(FinSampleCount(fins.layout, n));
  p_S.x.setConstant(fins.station_aft_of_nose_m);
  const double c = std::cos(fin_roll_rad), s = std::sin(fin_roll_rad);
  auto set = [&](Eigen::Index k, double y_f, double z_f) {
    p_S.y(k) = c * y_f + s * z_f;
    p_S.z(k) = -s * y_f + c * z_f;
  };
  set(0, 0.0, 0.0);
  for (int i = 0; i < n; ++i) {
    const double y = rule.y_m(i);
    set(1 + i, y, 0.0);
    set(1 + n + i, -y, 0.0);
    if (fins.layout == geometry::EmpennageLayout::kCruciform) {
      set(1 + 2 * n + i, 0.0, -y);
      set(1 + 3 * n + i, 0.0, y);
    }
  }
  return p_S;
}

}  // namespace storesep::loads
