// Fin sample points (report eq 56) in the store loads frame S and the convergence of the span
// integrals built on them.
#include "engine/loads/empennage_sampling.hpp"

#include <gtest/gtest.h>

#include <boost/math/quadrature/tanh_sinh.hpp>
#include <cmath>
#include <complex>
#include <numbers>
#include <stdexcept>
#include <vector>

#include "empennage_test_support.hpp"
#include "engine/loads/empennage_loads.hpp"
#include "engine/loads/empennage_span_loading.hpp"

namespace storesep::loads {
namespace {

constexpr double kPi = std::numbers::pi;
using geometry::EmpennageLayout;
using testing::MakeFins;

TEST(FinSamplePoints, LieOnThePanelsRolledByPhiF) {
  const double a = 0.15, s = 0.4, phi = 0.35;
  const int n = 5;
  const auto fins = MakeFins(EmpennageLayout::kCruciform, a, s, phi, 2.75);
  const Vec3Batch p_S = CalcFinSamplePoints_S(fins, phi, n);
  ASSERT_EQ(p_S.size(), 1 + 4 * n);
  ASSERT_EQ(FinSampleCount(EmpennageLayout::kPlanar, n), 1 + 2 * n);
  const SpanQuadrature rule = MakeSpanQuadrature(a, s, n);
  // Fin axes in (y_s, z_s): phi_f > 0 is right wing down (report fig 10).
  const Eigen::Vector2d y_f(std::cos(phi), -std::sin(phi));
  const Eigen::Vector2d z_f(std::sin(phi), std::cos(phi));
  EXPECT_EQ(p_S(0), Vec3(2.75, 0.0, 0.0));
  const Eigen::Vector2d directions[4] = {y_f, -y_f, -z_f, z_f};  // F1 right, F2 left, F3 lower, F4 upper
  for (int fin = 0; fin < 4; ++fin) {
    for (int i = 0; i < n; ++i) {
      const Vec3 p = p_S(1 + fin * n + i);
      EXPECT_DOUBLE_EQ(p.x(), 2.75);
      const Eigen::Vector2d expected = rule.y_m(i) * directions[fin];
      EXPECT_NEAR(p.y(), expected.x(), 1e-15) << fin << " " << i;
      EXPECT_NEAR(p.z(), expected.y(), 1e-15) << fin << " " << i;
    }
  }
  for (int i = 0; i < n; ++i) {
    EXPECT_GT(rule.y_m(i), a);
    EXPECT_LT(rule.y_m(i), s);
    if (i > 0) {
      EXPECT_GT(rule.y_m(i), rule.y_m(i - 1));
    }
  }
  EXPECT_THROW(MakeSpanQuadrature(a, s, 0), std::invalid_argument);
  EXPECT_THROW(MakeSpanQuadrature(s, a, 4), std::invalid_argument);
}

TEST(SpanQuadrature, IntegratesTipSquareRootAndRootBehaviourExactly) {
  // sqrt(s - y) is analytic in the angle variable, so a few points integrate it to round-off.
  const double a = 0.2, s = 0.7;
  const SpanQuadrature rule = MakeSpanQuadrature(a, s, 12);
  EXPECT_NEAR(rule.weight_m.sum(), s - a, 1e-15);
  const double exact = (2.0 / 3.0) * std::pow(s - a, 1.5);
  EXPECT_NEAR((rule.weight_m * (s - rule.y_m).sqrt()).sum(), exact, 1e-15);
  const double exact_b = (4.0 / 15.0) * std::pow(s - a, 2.5);
  EXPECT_NEAR((rule.weight_m * (s - rule.y_m).sqrt() * (rule.y_m - a)).sum(), exact_b, 1e-15);
}

// Bernstein-ellipse parameter of the angle-variable rule for a singularity of the integrand at
// real y_c < a: Gauss-Legendre errors then fall like rho^(-2n).
double BernsteinRho(double y_c, double a, double s) {
  const double u = 1.0 - 2.0 * (y_c - a) / (s - a);  // cos tau at the singularity, > 1
  const std::complex<double> tau(0.0, std::acosh(u));
  const std::complex<double> x = 2.0 * tau / kPi - 1.0;
  const std::complex<double> root = std::sqrt(x - 1.0) * std::sqrt(x + 1.0);
  return std::max(std::abs(x + root), std::abs(x - root));
}

TEST(SpanQuadrature, NormalForceConvergesGeometricallyAtThePredictedRate) {
  // Uniform flow: the integrand (1 + a^2/y^2)(c c_l)_s is singular at y = a^2/s, 0, -a^2/s, -s
  // (all inside the body); the nearest in the Bernstein sense sets the rate.
  const double a = 0.25, s = 0.5, alpha = 0.05;
  const ReferenceGeometry reference = testing::MakeReference();
  const double exact = std::pow(1.0 + a / s, 2) * 2.0 * kPi * (s - a) * (s - a) / reference.area_m2 * alpha;
  auto error = [&](int n) {
    const EmpennageLoadModel model(MakeFins(EmpennageLayout::kPlanar, a, s), reference, testing::SlenderSlope(a, s), n);
    Eigen::ArrayXd v = Eigen::ArrayXd::Zero(model.sample_count()), w = Eigen::ArrayXd::Constant(model.sample_count(), alpha);
    return std::abs(model.CalcCoefficients(v, w, 0.0).normal / exact - 1.0);
  };
  double rho = 1e300;
  for (double y_c : {a * a / s, 0.0, -a * a / s, -s}) rho = std::min(rho, BernsteinRho(y_c, a, s));
  const int n1 = 8, n2 = 12;
  const double observed_rho = std::pow(error(n1) / error(n2), 1.0 / (2.0 * (n2 - n1)));
  EXPECT_NEAR(observed_rho / rho, 1.0, 0.1) << "observed " << observed_rho << " predicted " << rho;
  EXPECT_LT(error(20), 1e-14);
}

// Observed algebraic order of the roll-damping integral int y c(y) dy against a tanh-sinh value.
template <class Loading>
double ObservedRollOrder(Loading loading, double a, double s, int n1, int n2) {
  boost::math::quadrature::tanh_sinh<double> ts;
  const double reference = ts.integrate([&](double y) { return y * loading(y, a, s); }, a, s, 1e-16);
  auto error = [&](int n) {
    const SpanQuadrature rule = MakeSpanQuadrature(a, s, n);
    double sum = 0.0;
    for (int i = 0; i < n; ++i) sum += rule.weight_m(i) * rule.y_m(i) * loading(rule.y_m(i), a, s);
    return std::abs(sum / reference - 1.0);
  };
  return std::log(error(n1) / error(n2)) / std::log(static_cast<double>(n2) / n1);
}

TEST(SpanQuadrature, RollingMomentIntegralsConvergeAtTwelfthOrder) {
  // The rolling loadings behave like (y - a)^2 log(y - a) at the junction; in the angle variable
  // (y - a ~ tau^2, dy ~ tau dtau) that is tau^5 log tau, for which Gauss-Legendre converges
  // like n^-(2*5 + 2) = n^-12.
  const double a = 0.25, s = 0.5;
  const double planar = ObservedRollOrder(PlanarRollSpanLoading, a, s, 10, 16);
  const double cruciform = ObservedRollOrder(CruciformRollSpanLoading, a, s, 10, 16);
  EXPECT_NEAR(planar, 12.0, 1.5);
  EXPECT_NEAR(cruciform, 12.0, 1.5);
}

}  // namespace
}  // namespace storesep::loads
