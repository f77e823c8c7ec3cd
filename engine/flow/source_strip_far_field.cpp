#include "engine/flow/source_strip_far_field.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <math.h>  // lgamma_r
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

// Appends the n_xi x n_eta Gauss product rule of the bilinear map q = c + b xi + e eta + d xi eta.
void AppendProductRule(const Vec3& c, const Vec3& b, const Vec3& e, const Vec3& d, int n_xi, int n_eta,
                       std::vector<Vec3>& points, std::vector<double>& weights) {
  const GaussLegendre g_xi = GaussLegendreRule(n_xi), g_eta = GaussLegendreRule(n_eta);
  for (std::size_t i = 0; i < g_xi.nodes.size(); ++i) {
    for (std::size_t j = 0; j < g_eta.nodes.size(); ++j) {
      const double xi = g_xi.nodes[i], eta = g_eta.nodes[j];
      points.push_back(c + b * xi + e * eta + d * xi * eta);
      weights.push_back(g_xi.weights[i] * g_eta.weights[j] * (b + d * eta).cross(e + d * xi).norm());
    }
  }
}

// log Γ(x) without std::lgamma, which writes the global `signgam` (C99, glibc): flows are built on
// several threads at once, and ThreadSanitizer reported that write as a race. glibc's lgamma_r is
// the same function with the sign returned instead, so the values are bit for bit std::lgamma's.
double LogGamma(double x) {
  int sign = 0;
  return ::lgamma_r(x, &sign);
}

// log of sqrt((2k + 1)!! (k + 1)!) / k!, with (2k + 1)!! = (2k + 1)! / (2^k k!).
double LogDerivativeFactor(int k) {
  const double log_double_factorial = LogGamma(2.0 * k + 2.0) - k * std::log(2.0) - LogGamma(k + 1.0);
  return 0.5 * (log_double_factorial + LogGamma(k + 2.0)) - LogGamma(k + 1.0);
}

double Bisect(const std::function<double(double)>& bound, double tolerance) {
  double lo = 0.0, hi = 1.0;  // bound(lo) <= tolerance < bound(hi)
  for (int i = 0; i < 40; ++i) {  // t to 1e-12: far below any use
    const double mid = 0.5 * (lo + hi);
    (bound(mid) <= tolerance ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

namespace {

// Moments m[k][j] = sum_i w_i u_i^(k-j) v_i^j (k <= kMomentDegreeLimit) about c in the in-plane axes.
using MomentTable = std::vector<std::vector<double>>;

MomentTable Moments(const std::vector<Vec3>& points, const std::vector<double>& weights, const Vec3& c,
                    const Vec3& u_axis, const Vec3& v_axis) {
  MomentTable m;
  for (int k = 0; k <= kMomentDegreeLimit; ++k) m.emplace_back(static_cast<std::size_t>(k) + 1, 0.0);
  std::array<double, kMomentDegreeLimit + 1> u_power{}, v_power{};
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 s_i = points[i] - c;
    u_power[0] = v_power[0] = 1.0;
    for (std::size_t k = 1; k <= kMomentDegreeLimit; ++k) {
      u_power[k] = u_power[k - 1] * s_i.dot(u_axis);
      v_power[k] = v_power[k - 1] * s_i.dot(v_axis);
    }
    for (std::size_t k = 0; k <= kMomentDegreeLimit; ++k) {
      for (std::size_t j = 0; j <= k; ++j) m[k][j] += weights[i] * u_power[k - j] * v_power[j];
    }
  }
  return m;
}

// The sheet's bilinear map about its vertex centroid, checked convex.
struct BilinearSheet {
  Vec3 c, b, e, d;  // q = c + b xi + e eta + d xi eta
  double radius;
  Vec3 u_axis, v_axis;
  MomentTable exact_moments;
};

BilinearSheet MakeBilinearSheet(const SourceStrip& strip) {
  const auto& q = strip.vertices_I;
  BilinearSheet sheet;
  sheet.c = 0.25 * (q[0] + q[1] + q[2] + q[3]);
  sheet.radius = 0.0;
  for (const Vec3& v : q) sheet.radius = std::max(sheet.radius, (v - sheet.c).norm());
  // Convex: every corner turns the same way about the sheet normal.
  const Vec3 normal = (q[2] - q[0]).cross(q[3] - q[1]);
  for (int k = 0; k < 4; ++k) {
    const Vec3 turn = (q[(k + 1) % 4] - q[k]).cross(q[(k + 2) % 4] - q[(k + 1) % 4]);
    if (!(turn.dot(normal) > 0.0)) throw std::invalid_argument("source strip far-field rule: the strip is not a convex quadrilateral");
  }
  sheet.b = 0.25 * (-q[0] + q[1] + q[2] - q[3]);
  sheet.e = 0.25 * (-q[0] - q[1] + q[2] + q[3]);
  sheet.d = 0.25 * (q[0] - q[1] + q[2] - q[3]);
  sheet.u_axis = sheet.b.normalized();
  sheet.v_axis = sheet.b.cross(sheet.e).normalized().cross(sheet.u_axis);
  // Exact moments from a rule exact to kMomentDegreeLimit (2n - 2 >= the limit whatever the Jacobian).
  std::vector<Vec3> points;
  std::vector<double> weights;
  const int n_reference = kMomentDegreeLimit / 2 + 1;
  AppendProductRule(sheet.c, sheet.b, sheet.e, sheet.d, n_reference, n_reference, points, weights);
  sheet.exact_moments = Moments(points, weights, sheet.c, sheet.u_axis, sheet.v_axis);
  return sheet;
}

SourceStripFarFieldRule MakeRule(const BilinearSheet& sheet, int n) {
  SourceStripFarFieldRule rule;
  rule.center_I = sheet.c;
  rule.radius_m = sheet.radius;
  const Vec3 &b = sheet.b, &e = sheet.e, &d = sheet.d;
  // The Jacobian (b + d eta) x (e + d xi) = b x e + xi (b x d) + eta (d x e) is linear, so a
  // direction along which it varies gets one more point.
  const double constant = b.cross(e).norm();
  const bool varies_in_xi = b.cross(d).norm() > 1e-12 * constant;
  const bool varies_in_eta = d.cross(e).norm() > 1e-12 * constant;
  const int n_xi = varies_in_xi ? n + 1 : n, n_eta = varies_in_eta ? n + 1 : n;
  // Degree k in position, times the Jacobian, is of degree k + [varies] in each parameter.
  rule.exact_degree = std::min(2 * n_xi - 1 - varies_in_xi, 2 * n_eta - 1 - varies_in_eta);
  AppendProductRule(sheet.c, b, e, d, n_xi, n_eta, rule.points_I, rule.weights_m2);
  for (double w : rule.weights_m2) rule.area_m2 += w;

  const MomentTable by_rule = Moments(rule.points_I, rule.weights_m2, sheet.c, sheet.u_axis, sheet.v_axis);
  for (int k = rule.exact_degree + 1; k <= kMomentDegreeLimit; ++k) {
    const auto row = static_cast<std::size_t>(k);
    double squared = 0.0, binomial = 1.0;  // C(k, j)
    for (std::size_t j = 0; j <= row; ++j) {
      const double error = sheet.exact_moments[row][j] - by_rule[row][j];
      squared += binomial * error * error;
      binomial = binomial * static_cast<double>(row - j) / static_cast<double>(j + 1);
    }
    rule.moment_error_norms.push_back(std::sqrt(squared));
    const double sharp = std::sqrt(squared) / (rule.area_m2 * std::pow(rule.radius_m, k)) * std::exp(LogDerivativeFactor(k));
    rule.error_coefficients.push_back(std::min(sharp, 2.0 * std::sqrt((k + 1.0) * (k + 2.0))));
  }
  return rule;
}

}  // namespace

SourceStripFarFieldRule MakeSourceStripFarFieldRule(const SourceStrip& strip, int points_per_direction) {
  if (points_per_direction < 1) throw std::invalid_argument("source strip far-field rule: needs >= 1 point per direction");
  return MakeRule(MakeBilinearSheet(strip), points_per_direction);
}

std::vector<SourceStripFarFieldRule> MakeSourceStripFarFieldRules(const SourceStrip& strip, int max_points_per_direction) {
  if (max_points_per_direction < 1) throw std::invalid_argument("source strip far-field rule: needs >= 1 point per direction");
  const BilinearSheet sheet = MakeBilinearSheet(strip);
  std::vector<SourceStripFarFieldRule> rules;
  for (int n = 1; n <= max_points_per_direction; ++n) rules.push_back(MakeRule(sheet, n));
  return rules;
}

namespace {

// sum_{n >= first} sqrt((n + 1)(n + 2)) t^n; once the term ratio t sqrt((n + 3) / (n + 1)) (falling
// in n) is below 1, the rest is at most term * ratio / (1 - ratio), which is added as an upper bound.
double GenericTail(int first, double t) {
  double tail = 0.0;
  double term = std::sqrt((first + 1.0) * (first + 2.0)) * std::pow(t, first);
  for (int n = first;; ++n) {
    tail += term;
    const double ratio = t * std::sqrt((n + 3.0) / (n + 1.0));
    if (ratio < 1.0) {
      const double rest = term * ratio / (1.0 - ratio);
      if (rest <= 1e-12 * tail || n > first + 100000) return tail + rest;
    }
    term *= ratio;
  }
}

// 1 / (lower bound of |v| in units of A / r^2) = (1 + t)^3 / (1 - t).
double InverseVelocityFloor(double t) { return (1.0 + t) * (1.0 + t) * (1.0 + t) / (1.0 - t); }

}  // namespace

double FarFieldRelativeErrorBound(int exact_degree, double t) {
  if (!(t < 1.0)) return std::numeric_limits<double>::infinity();
  if (t <= 0.0) return 0.0;
  return 2.0 * GenericTail(exact_degree + 1, t) * InverseVelocityFloor(t);
}

double FarFieldRuleRelativeErrorBound(const SourceStripFarFieldRule& rule, double t) {
  if (!(t < 1.0)) return std::numeric_limits<double>::infinity();
  if (t <= 0.0) return 0.0;
  // In units of A / r^2: coefficient_k t^k per computed degree, the generic tail above them.
  double sum = 0.0, power = std::pow(t, rule.exact_degree + 1);
  for (double coefficient : rule.error_coefficients) {
    sum += coefficient * power;
    power *= t;
  }
  const int k = rule.exact_degree + 1 + static_cast<int>(rule.error_coefficients.size());
  sum += 2.0 * GenericTail(k, t);
  return sum * InverseVelocityFloor(t);
}

double FarFieldAcceptanceRatio(int exact_degree, double relative_tolerance) {
  if (!(relative_tolerance > 0.0)) throw std::invalid_argument("far-field acceptance ratio: tolerance must be > 0");
  return Bisect([&](double t) { return FarFieldRelativeErrorBound(exact_degree, t); }, relative_tolerance);
}

double FarFieldAcceptanceRatio(const SourceStripFarFieldRule& rule, double relative_tolerance) {
  if (!(relative_tolerance > 0.0)) throw std::invalid_argument("far-field acceptance ratio: tolerance must be > 0");
  return Bisect([&](double t) { return FarFieldRuleRelativeErrorBound(rule, t); }, relative_tolerance);
}

}  // namespace storesep::flow
