#include "engine/flow/source_strip_far_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <boost/math/special_functions/legendre.hpp>
#include <Eigen/Geometry>

namespace storesep::flow {
namespace {

struct GaussLegendre {
  std::vector<double> nodes, weights;  // on [-1, 1]
};

GaussLegendre GaussLegendreRule(int n) {
  GaussLegendre rule;
  // Boost gives the non-negative zeros of P_n; w = 2 / ((1 - x^2) P_n'(x)^2).
  for (double x : boost::math::legendre_p_zeros<double>(n)) {
    const double dp = boost::math::legendre_p_prime(n, x);
    const double w = 2.0 / ((1.0 - x * x) * dp * dp);
    rule.nodes.push_back(x);
    rule.weights.push_back(w);
    if (x != 0.0) {
      rule.nodes.push_back(-x);
      rule.weights.push_back(w);
    }
  }
  return rule;
}

}  // namespace

SourceStripFarFieldRule MakeSourceStripFarFieldRule(const SourceStrip& strip, int points_per_direction) {
  if (points_per_direction < 1) throw std::invalid_argument("source strip far-field rule: needs >= 1 point per direction");
  const auto& q = strip.vertices_I;
  SourceStripFarFieldRule rule;
  rule.center_I = 0.25 * (q[0] + q[1] + q[2] + q[3]);
  for (const Vec3& v : q) rule.radius_m = std::max(rule.radius_m, (v - rule.center_I).norm());

  // Convex: every corner turns the same way about the sheet normal.
  const Vec3 normal = (q[2] - q[0]).cross(q[3] - q[1]);
  for (int k = 0; k < 4; ++k) {
    const Vec3 turn = (q[(k + 1) % 4] - q[k]).cross(q[(k + 2) % 4] - q[(k + 1) % 4]);
    if (!(turn.dot(normal) > 0.0)) throw std::invalid_argument("source strip far-field rule: the strip is not a convex quadrilateral");
  }
  // q(xi, eta) = c + b xi + e eta + d xi eta; the Jacobian (b + d eta) x (e + d xi) = b x e +
  // xi (b x d) + eta (d x e) is linear, so a direction along which it varies gets one more point.
  const Vec3 b = 0.25 * (-q[0] + q[1] + q[2] - q[3]);
  const Vec3 e = 0.25 * (-q[0] - q[1] + q[2] + q[3]);
  const Vec3 d = 0.25 * (q[0] - q[1] + q[2] - q[3]);
  const double constant = b.cross(e).norm();
  const int n = points_per_direction;
  const bool varies_in_xi = b.cross(d).norm() > 1e-12 * constant;
  const bool varies_in_eta = d.cross(e).norm() > 1e-12 * constant;
  const int n_xi = varies_in_xi ? n + 1 : n, n_eta = varies_in_eta ? n + 1 : n;
  // Degree k in position, times the Jacobian, is of degree k + [varies] in each parameter.
  rule.exact_degree = std::min(2 * n_xi - 1 - varies_in_xi, 2 * n_eta - 1 - varies_in_eta);
  const GaussLegendre g_xi = GaussLegendreRule(n_xi), g_eta = GaussLegendreRule(n_eta);
  for (std::size_t i = 0; i < g_xi.nodes.size(); ++i) {
    for (std::size_t j = 0; j < g_eta.nodes.size(); ++j) {
      const double xi = g_xi.nodes[i], eta = g_eta.nodes[j];
      rule.points_I.push_back(rule.center_I + b * xi + e * eta + d * xi * eta);
      rule.weights_m2.push_back(g_xi.weights[i] * g_eta.weights[j] * (b + d * eta).cross(e + d * xi).norm());
    }
  }
  return rule;
}

double FarFieldRelativeErrorBound(int exact_degree, double t) {
  if (!(t < 1.0)) return std::numeric_limits<double>::infinity();
  if (t <= 0.0) return 0.0;
  // sum_{n > D} sqrt((n + 1)(n + 2)) t^n; once the term ratio t sqrt((n + 3) / (n + 1)) (falling in
  // n) is below 1, the rest is at most term * ratio / (1 - ratio), which is added as an upper bound.
  double tail = 0.0;
  double term = std::sqrt((exact_degree + 2.0) * (exact_degree + 3.0)) * std::pow(t, exact_degree + 1);
  for (int n = exact_degree + 1;; ++n) {
    tail += term;
    const double ratio = t * std::sqrt((n + 3.0) / (n + 1.0));
    if (ratio < 1.0) {
      const double rest = term * ratio / (1.0 - ratio);
      if (rest <= 1e-12 * tail || n > exact_degree + 100000) {
        tail += rest;
        break;
      }
    }
    term *= ratio;
  }
  return 2.0 * tail * (1.0 + t) * (1.0 + t) * (1.0 + t) / (1.0 - t);
}

double FarFieldAcceptanceRatio(int exact_degree, double relative_tolerance) {
  if (!(relative_tolerance > 0.0)) throw std::invalid_argument("far-field acceptance ratio: tolerance must be > 0");
  double lo = 0.0, hi = 1.0;  // bound(lo) <= tolerance < bound(hi)
  for (int i = 0; i < 60; ++i) {
    const double mid = 0.5 * (lo + hi);
    (FarFieldRelativeErrorBound(exact_degree, mid) <= relative_tolerance ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace storesep::flow
