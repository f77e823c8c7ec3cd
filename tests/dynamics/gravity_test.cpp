#include "engine/dynamics/gravity.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/common/units.hpp"
#include "engine/dynamics/attitude.hpp"

namespace storesep::dynamics {
namespace {

constexpr double kG = units::kStandardGravity_mps2;

// Independent construction of eq 66: a local-horizontal frame N (north-ish forward, right, down),
// the aircraft frame A pitched nose-up by θ_f about N's y axis.
Mat3 AircraftInHorizon(double theta_f) {
  return Eigen::AngleAxisd(theta_f, Vec3::UnitY()).toRotationMatrix();  // R_NA
}

TEST(Gravity, AircraftFrameComponentsFollowFromThePitchAttitude) {
  const double alpha = units::DegreesToRadians(6.0), gamma = units::DegreesToRadians(-15.0);
  const Mat3 R_NA = AircraftInHorizon(alpha + gamma);
  const Vec3 g_A_expected = R_NA.transpose() * Vec3(0.0, 0.0, kG);
  EXPECT_LT((CalcGravityInAircraftFrame(alpha, gamma) - g_A_expected).norm(), 1e-14);
  // The pitch θ_f = α + γ is the one for which the flight path (A moves along (cos α, 0, sin α) in A,
  // frames.md) climbs at γ: in N its downward component is -V sin γ.
  const Vec3 path_N = R_NA * Vec3(std::cos(alpha), 0.0, std::sin(alpha));
  EXPECT_NEAR(path_N.z(), -std::sin(gamma), 1e-15);
  EXPECT_NEAR(path_N.x(), std::cos(gamma), 1e-15);
}

TEST(Gravity, LevelFlightAtZeroIncidenceIsStraightDown) {
  const Vec3 g_A = CalcGravityInAircraftFrame(0.0, 0.0);
  EXPECT_DOUBLE_EQ(g_A.z(), kG);
  EXPECT_DOUBLE_EQ(g_A.x(), 0.0);
  // Nose-up aircraft: gravity has a component toward its tail (-ξ).
  EXPECT_LT(CalcGravityInAircraftFrame(0.1, 0.0).x(), 0.0);
}

TEST(Gravity, BodyFrameUsesTheTransposeOfTheDirectionCosineMatrix) {
  const Vec3 g_A(0.0, 0.0, kG);
  // A store pitched 30 deg nose down relative to A: its x axis points partly down, so gravity has a
  // positive (forward) body x component.
  const Mat3 R_AB = RotationFromYawPitchRoll({0.0, units::DegreesToRadians(-30.0), 0.0});
  const Vec3 g_B = CalcGravityInBodyFrame(R_AB, g_A);
  EXPECT_NEAR(g_B.x(), kG * 0.5, 1e-13);
  EXPECT_NEAR(g_B.z(), kG * std::sqrt(3.0) / 2.0, 1e-13);
  // The printed eq 67 ([A] instead of [A]') gives the opposite sign here.
  EXPECT_LT((R_AB * g_A).x(), 0.0);
  // Rolled right wing down: gravity acquires a +y (toward the lowered right wing) component.
  EXPECT_GT(CalcGravityInBodyFrame(RotationFromYawPitchRoll({0.0, 0.0, 0.3}), g_A).y(), 0.0);
}

TEST(Gravity, LoadsAboutTheMomentCenterAreTheWeightAtTheMassCenter) {
  const MassProperties mp =
      MassProperties::AboutCenterOfMass(200.0, Vec3(0.2, -0.05, 0.1), Vec3(1.0, 10.0, 10.0).asDiagonal());
  const Vec3 g_B(1.5, -0.7, 9.6);
  const BodyLoads l = CalcGravityLoads(mp, g_B);
  EXPECT_LT((l.f_B - 200.0 * g_B).norm(), 1e-12);
  // Report eq 71 second terms, written out.
  const double xb = 0.2, yb = -0.05, zb = 0.1;
  const Vec3 m71 = 200.0 * Vec3(g_B.z() * yb - g_B.y() * zb, g_B.x() * zb - g_B.z() * xb, g_B.y() * xb - g_B.x() * yb);
  EXPECT_LT((l.m_O_B - m71).norm(), 1e-12);
}

}  // namespace
}  // namespace storesep::dynamics
