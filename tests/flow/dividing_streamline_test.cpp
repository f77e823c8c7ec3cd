#include "engine/flow/dividing_streamline.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "engine/flow/point_sources.hpp"

namespace storesep::flow {
namespace {

constexpr double kPi = std::numbers::pi;

// The stream function was derived by hand; its derivatives must give the kernel's velocity:
// u_s = 1 + (1/r) dpsi/dr and u_r = -(1/r) dpsi/ds (psi includes the unit free stream).
TEST(SourceStreamFunction, DerivativesReproduceTheSourceKernel) {
  Eigen::ArrayXd stations(3), strengths(3);
  stations << 0.2, 0.9, 1.6;
  strengths << 0.05, 0.02, -0.07;
  const PointSourceSet sources(Vec3::Zero(), Vec3::UnitX(), stations, strengths);
  const double h = 1e-6;
  for (const auto& [s, r] : {std::pair{-0.5, 0.3}, {0.5, 0.05}, {1.2, 0.4}, {3.0, 1.5}}) {
    const Vec3 v = sources.InducedVelocity(Vec3(s, r, 0.0));
    const double dpsi_dr = (SourceStreamFunction(stations, strengths, s, r + h) -
                            SourceStreamFunction(stations, strengths, s, r - h)) / (2 * h);
    const double dpsi_ds = (SourceStreamFunction(stations, strengths, s + h, r) -
                            SourceStreamFunction(stations, strengths, s - h, r)) / (2 * h);
    EXPECT_NEAR(dpsi_dr / r, 1.0 + v.x(), 1e-7) << "s = " << s << ", r = " << r;
    EXPECT_NEAR(-dpsi_ds / r, v.y(), 1e-7) << "s = " << s << ", r = " << r;
  }
  // psi = 0 on the axis upstream of every source (the dividing streamline's origin).
  EXPECT_NEAR(SourceStreamFunction(stations, strengths, -1.0, 0.0), 0.0, 1e-15);
}

// Rankine half body of one source Q (per unit speed): the stagnation point lies sqrt(Q / 4 pi)
// upstream, the radius at the source station is sqrt(Q / 2 pi) (psi = r^2/2 - Q/(4 pi) = 0) and
// the asymptotic radius is sqrt(Q / pi).
TEST(DividingStreamlineRadius, RankineHalfBody) {
  const double q = 0.3;
  Eigen::ArrayXd stations(1), strengths(1);
  stations << 1.0;
  strengths << q;
  EXPECT_NEAR(DividingStreamlineRadius(stations, strengths, 1.0, 2.0), std::sqrt(q / (2 * kPi)), 1e-10);
  EXPECT_NEAR(DividingStreamlineRadius(stations, strengths, 1e4, 2.0), std::sqrt(q / kPi), 1e-6);
  const double stagnation = 1.0 - std::sqrt(q / (4 * kPi));
  EXPECT_EQ(DividingStreamlineRadius(stations, strengths, stagnation - 0.01, 2.0), 0.0);
  EXPECT_GT(DividingStreamlineRadius(stations, strengths, stagnation + 0.01, 2.0), 0.0);
  // A search radius that is too small is widened rather than returning a wrong root.
  EXPECT_NEAR(DividingStreamlineRadius(stations, strengths, 1e4, 0.01), std::sqrt(q / kPi), 1e-6);
}

}  // namespace
}  // namespace storesep::flow
