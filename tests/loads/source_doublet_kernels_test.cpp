// Singularity velocities of App. III against finite differences of their potentials and, for the
// semi-infinite wake doublet, against quadrature of point doublets.

#include "engine/loads/source_doublet_kernels.hpp"

#include <cmath>
#include <numbers>

#include <boost/math/quadrature/exp_sinh.hpp>
#include <gtest/gtest.h>

namespace storesep::loads {
namespace {

constexpr double kPi = std::numbers::pi;

// Potentials in Cartesian (x, y, z), y = r cos(theta), z = r sin(theta).
double SourcePotential(double x, double y, double z, double xi) {
  return -1.0 / (4.0 * kPi * std::sqrt((x - xi) * (x - xi) + y * y + z * z));
}
double DoubletPotential(double x, double y, double z, double xi) {
  const double d2 = (x - xi) * (x - xi) + y * y + z * z;
  return z / (4.0 * kPi * d2 * std::sqrt(d2));
}

struct Gradient {
  double x, r, theta;
};
// Central differences in x and r, and (1/r) d/dtheta, at (x, r, theta).
template <class Phi>
Gradient CylindricalGradient(const Phi& phi, double x, double r, double theta) {
  const auto at = [&](double xx, double rr, double tt) { return phi(xx, rr * std::cos(tt), rr * std::sin(tt)); };
  const double h = 1e-5;
  return {(at(x + h, r, theta) - at(x - h, r, theta)) / (2 * h), (at(x, r + h, theta) - at(x, r - h, theta)) / (2 * h),
          (at(x, r, theta + h) - at(x, r, theta - h)) / (2 * h * r)};
}

TEST(SourceDoubletKernels, PointSourceIsTheGradientOfItsPotential) {
  for (const auto& [x, r, xi] : {std::tuple{0.3, 0.1, 0.0}, std::tuple{-0.2, 0.25, 0.4}, std::tuple{1.0, 0.05, 0.97}}) {
    const auto g = CylindricalGradient([&](double a, double b, double c) { return SourcePotential(a, b, c, xi); }, x, r, 0.7);
    const AxialRadialVelocity v = PointSourceVelocity(x, r, xi);
    EXPECT_NEAR(v.u_x, g.x, 1e-7 * std::abs(g.x) + 1e-9);
    EXPECT_NEAR(v.u_r, g.r, 1e-7 * std::abs(g.r) + 1e-9);
  }
}

TEST(SourceDoubletKernels, VerticalDoubletIsTheGradientOfItsPotentialAndIII24AsPrintedIsNot) {
  for (const auto& [x, r, xi] : {std::tuple{0.3, 0.1, 0.0}, std::tuple{-0.2, 0.25, 0.4}, std::tuple{1.0, 0.05, 0.97}}) {
    const double theta = 0.7;
    const auto g = CylindricalGradient([&](double a, double b, double c) { return DoubletPotential(a, b, c, xi); }, x, r, theta);
    const AxialRadialVelocity v = PointDoubletVelocity(x, r, xi);
    EXPECT_NEAR(v.u_x * std::sin(theta), g.x, 1e-6 * std::abs(g.x));
    EXPECT_NEAR(v.u_r * std::sin(theta), g.r, 1e-6 * std::abs(g.r));
    // u_theta = cos(theta) / (4 pi d^3) as III-26 prints.
    const double d2 = (x - xi) * (x - xi) + r * r;
    EXPECT_NEAR(std::cos(theta) / (4 * kPi * d2 * std::sqrt(d2)), g.theta, 1e-6 * std::abs(g.theta));
    // III-24 as printed: first term of u_r over d^5 instead of d^3; it is not the gradient.
    const double printed_ur = std::sin(theta) / (4 * kPi) * (1.0 / (d2 * d2 * std::sqrt(d2)) - 3 * r * r / (d2 * d2 * std::sqrt(d2)));
    EXPECT_GT(std::abs(printed_ur - g.r), 0.1 * std::abs(g.r));
  }
}

TEST(SourceDoubletKernels, SemiInfiniteLineDoubletIsTheIntegralOfPointDoublets) {
  boost::math::quadrature::exp_sinh<double> integrator;
  for (const auto& [x, r, xi0] : {std::tuple{0.0, 0.1, 0.5}, std::tuple{0.6, 0.1, 0.5}, std::tuple{3.0, 0.2, 0.5},
                                  std::tuple{-2.0, 0.15, 0.5}}) {
    const auto ux = integrator.integrate([&](double t) { return PointDoubletVelocity(x, r, xi0 + t).u_x; });
    const auto ur = integrator.integrate([&](double t) { return PointDoubletVelocity(x, r, xi0 + t).u_r; });
    const AxialRadialVelocity v = SemiInfiniteLineDoubletVelocity(x, r, xi0);
    EXPECT_NEAR(v.u_x, ux, 1e-10 * std::abs(ux) + 1e-12) << x;
    EXPECT_NEAR(v.u_r, ur, 1e-10 * std::abs(ur) + 1e-12) << x;
  }
  // Far downstream: the two-dimensional cylinder doublet, u_r = -m / (2 pi r^2).
  const AxialRadialVelocity far = SemiInfiniteLineDoubletVelocity(1e4, 0.3, 0.0);
  EXPECT_NEAR(far.u_r, -1.0 / (2 * kPi * 0.09), 1e-8);
  EXPECT_NEAR(far.u_x, 0.0, 1e-10);
}

}  // namespace
}  // namespace storesep::loads
