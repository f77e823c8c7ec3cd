// Compressibility (report section 3, eq 1-3, 36): the stretch is the identity at Mach 0, and a
// slender body's compressible perturbation, computed as the report does (fit on the stretched
// body, evaluate at the stretched point, transform back with eq 36), follows the slender-body
// prediction of the Goethert rule.
#include <cmath>
#include <numbers>
#include <string>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <gtest/gtest.h>

#include "engine/flow/body_source_fit.hpp"
#include "engine/flow/prandtl_glauert.hpp"

namespace storesep::flow {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(MachStretch, IsTheIdentityAtMachZero) {
  const MachStretch stretch(0.0);
  const Vec3 p(-3.2, 1.1, 0.4), v(0.01, -0.02, 0.03);
  EXPECT_EQ(stretch.Beta(), 1.0);
  EXPECT_EQ(stretch.ToIncompressible(p), p);
  EXPECT_EQ(stretch.PerturbationToCompressible(v), v);
  EXPECT_EQ(stretch.IncompressibleAngle(0.1), 0.1);
  EXPECT_EQ(stretch.StretchDirection(p), p.normalized());
}

TEST(MachStretch, StretchesOnlyTheAxialCoordinateAndScalesPerturbationsByEq2) {
  const MachStretch stretch(0.6);
  EXPECT_DOUBLE_EQ(stretch.Beta(), 0.8);
  const Vec3 p(-4.0, 1.0, 2.0);
  EXPECT_TRUE(stretch.ToIncompressible(p).isApprox(Vec3(-5.0, 1.0, 2.0)));
  EXPECT_TRUE(stretch.ToCompressible(stretch.ToIncompressible(p)).isApprox(p));
  EXPECT_TRUE(stretch.PerturbationToCompressible(Vec3(0.64, 0.8, 0.8)).isApprox(Vec3(1.0, 1.0, 1.0)));
  Vec3Batch batch(1);
  batch.Set(0, Vec3(0.64, 0.8, -0.8));
  stretch.PerturbationToCompressibleInPlace(batch);
  EXPECT_TRUE(batch(0).isApprox(Vec3(1.0, 1.0, -1.0)));
  // An axis inclined by theta keeps its lateral rise over a 1/beta longer run.
  const double theta = 0.2;
  const Vec3 d = stretch.StretchDirection(Vec3(std::cos(theta), 0.0, std::sin(theta)));
  EXPECT_NEAR(std::atan2(d.z(), d.x()), stretch.IncompressibleSlopeAngle(theta), 1e-15);
  EXPECT_NEAR(stretch.IncompressibleSlopeAngle(1e-4), stretch.IncompressibleAngle(1e-4), 1e-12);
  EXPECT_THROW(MachStretch(1.0), std::invalid_argument);
  EXPECT_THROW(MachStretch(-0.1), std::invalid_argument);
}

// Parabolic-arc body r = 4 R s/L (1 - s/L), thickness ratio 2R/L = 0.1, closed and pointed.
geometry::BodyProfile ParabolicArcBody(double length, double max_radius) {
  geometry::ProfileSegment arc;
  arc.shape = geometry::ProfileSegment::Shape::kPolynomial;
  arc.length_m = length;
  arc.coefficients = {0.0, 4.0 * max_radius / length, -4.0 * max_radius / (length * length)};
  geometry::BodyProfileSpec spec;
  spec.segments = {arc};
  spec.base = geometry::BaseKind::kClosed;
  return geometry::BodyProfile(spec);
}

// The body's nose at the origin of A, its axis along -xi (aft): placed in I the same way.
Vec3 CompressiblePerturbation(const BodySourceFit& fit, const MachStretch& stretch, const Vec3& p_A) {
  const PointSourceSet sources_I = fit.Placed(Vec3::Zero(), stretch.StretchDirection(-Vec3::UnitX()));
  return stretch.PerturbationToCompressible(sources_I.InducedVelocity(stretch.ToIncompressible(p_A)));
}

// Independent prediction: linearised compressible flow solved directly, without any stretch,
// by the slender-body line source of strength V S'(xi) (Ashley and Landahl, ch. 6):
//   phi = -(1/4 pi) int S'(xi) dxi / sqrt((x - xi)^2 + beta^2 r^2),
// so u = (1/4 pi) int S' (x - xi) / D^3 dxi, v = (1/4 pi) int S' beta^2 r / D^3 dxi. Near the axis
// this gives the Goethert-rule scaling of slender bodies: the Mach number enters u only through
// S''(x) ln(beta) / (2 pi), not as the 2-D factor 1/beta, and v not at all to leading order.
struct LineSourcePrediction {
  double u_aft;
  double v_radial;
};

LineSourcePrediction CompressibleLineSource(const geometry::BodyProfile& body, double beta, double s, double r) {
  const auto s_prime = [&](double xi) { return 2.0 * kPi * body.Radius(xi) * body.Slope(xi); };
  const auto d3 = [&](double xi) { return std::pow((s - xi) * (s - xi) + beta * beta * r * r, 1.5); };
  using Quadrature = boost::math::quadrature::gauss_kronrod<double, 61>;
  const double u = Quadrature::integrate([&](double xi) { return s_prime(xi) * (s - xi) / d3(xi); }, 0.0,
                                         body.Length(), 15, 1e-12);
  const double v = Quadrature::integrate([&](double xi) { return s_prime(xi) * beta * beta * r / d3(xi); }, 0.0,
                                         body.Length(), 15, 1e-12);
  return {u / (4.0 * kPi), v / (4.0 * kPi)};
}

// The pipeline: fit on the stretched body (eq 1), evaluate at the stretched field point, back-
// transform with eq 36. Thickness ratio 0.05. The line source S' misrepresents the exact body's
// source distribution by O(tau^2 ln tau) of the perturbation (at tau = 0.1 the differences were
// three times larger, as that order predicts). Measured at tau = 0.05: u within 1.9 %, the Mach
// increment of u within 4.9 %, v within 1.9 %; asserted at 3 %, 6 %, 2.5 %. The near-axis
// formula S'' ln(beta) / (2 pi) holds to 8.1 % at r = 1.2 R (finite-r terms), asserted at 12 %.
TEST(Compressibility, SlenderBodyPerturbationFollowsTheGoethertRule) {
  const double length = 3.0, max_radius = 0.075;
  const geometry::BodyProfile body = ParabolicArcBody(length, max_radius);
  const MachStretch incompressible(0.0), stretch(0.6);
  const BodySourceFit fit0 = FitBodySources(body, 0.0);
  const BodySourceFit fitm = FitBodySources(body, stretch.Mach());
  ASSERT_TRUE(fit0.Report().acceptable) << fit0.Report().warning;
  ASSERT_TRUE(fitm.Report().acceptable) << fitm.Report().warning;
  for (double fraction : {0.35, 0.5, 0.65}) {
    const double s = fraction * length;
    for (double r : {1.5 * max_radius, 2.0 * max_radius, 3.0 * max_radius}) {
      const Vec3 p_A(-s, 0.0, r);
      const Vec3 u0 = CompressiblePerturbation(fit0, incompressible, p_A);
      const Vec3 um = CompressiblePerturbation(fitm, stretch, p_A);
      const LineSourcePrediction p0 = CompressibleLineSource(body, 1.0, s, r);
      const LineSourcePrediction pm = CompressibleLineSource(body, stretch.Beta(), s, r);
      const std::string where = "s = " + std::to_string(s) + ", r = " + std::to_string(r);
      // Axial perturbation in A is along +xi, i.e. minus the aft component.
      EXPECT_NEAR(-um.x(), pm.u_aft, 0.03 * std::abs(pm.u_aft)) << where;
      EXPECT_NEAR(-(um.x() - u0.x()), pm.u_aft - p0.u_aft, 0.06 * std::abs(pm.u_aft - p0.u_aft)) << where;
      EXPECT_NEAR(um.z(), pm.v_radial, 0.025 * std::abs(pm.v_radial) + 1e-5) << where;
    }
  }
  // The slender-body statement itself, close to the surface at mid-body (S' = 0 there):
  // du = S'' ln(beta) / (2 pi) with S'' = -16 pi R^2 / L^2, and it is far from 2-D scaling.
  const double s_mid = 0.5 * length, r_near = 1.2 * max_radius;
  const double du = -(CompressiblePerturbation(fitm, stretch, Vec3(-s_mid, 0, r_near)).x() -
                      CompressiblePerturbation(fit0, incompressible, Vec3(-s_mid, 0, r_near)).x());
  const double s_second = -16.0 * kPi * max_radius * max_radius / (length * length);
  const double predicted = s_second * std::log(stretch.Beta()) / (2.0 * kPi);
  EXPECT_NEAR(du, predicted, 0.12 * predicted);
  const double u0_mid = -CompressiblePerturbation(fit0, incompressible, Vec3(-s_mid, 0, r_near)).x();
  EXPECT_LT((u0_mid + du) / u0_mid, 0.5 * (1.0 + 1.0 / stretch.Beta()));
}

}  // namespace
}  // namespace storesep::flow
