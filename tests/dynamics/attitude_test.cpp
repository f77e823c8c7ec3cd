#include "engine/dynamics/attitude.hpp"

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace storesep::dynamics {
namespace {

constexpr double kPi = std::numbers::pi;

// Uniform in [lo, hi) from raw mt19937_64 bits (the engine's output is specified by the standard;
// the distributions are not).
double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// A body frame given by where its axes point in A: the columns of R_AB.
Mat3 FromAxes(const Vec3& x_B_in_A, const Vec3& y_B_in_A) {
  Mat3 r;
  r.col(0) = x_B_in_A.normalized();
  r.col(1) = y_B_in_A.normalized();
  r.col(2) = r.col(0).cross(r.col(1));
  return r;
}

TEST(YawPitchRoll, NoseUpIsPositivePitch) {
  const double a = 0.2;
  // ζ is down, so "nose up" means the store x axis gains a negative ζ component.
  const YawPitchRoll e = YawPitchRollFromRotation(FromAxes({std::cos(a), 0.0, -std::sin(a)}, Vec3::UnitY()));
  EXPECT_NEAR(e.pitch, a, 1e-15);
  EXPECT_NEAR(e.yaw, 0.0, 1e-15);
  EXPECT_NEAR(e.roll, 0.0, 1e-15);
}

TEST(YawPitchRoll, NoseRightIsPositiveYaw) {
  const double a = 0.3;
  const YawPitchRoll e = YawPitchRollFromRotation(
      FromAxes({std::cos(a), std::sin(a), 0.0}, {-std::sin(a), std::cos(a), 0.0}));
  EXPECT_NEAR(e.yaw, a, 1e-15);
  EXPECT_NEAR(e.pitch, 0.0, 1e-15);
  EXPECT_NEAR(e.roll, 0.0, 1e-15);
}

TEST(YawPitchRoll, RightWingDownIsPositiveRoll) {
  const double a = 0.4;
  // The right wing (store y axis) gains a positive (downward) ζ component.
  const YawPitchRoll e = YawPitchRollFromRotation(FromAxes(Vec3::UnitX(), {0.0, std::cos(a), std::sin(a)}));
  EXPECT_NEAR(e.roll, a, 1e-15);
  EXPECT_NEAR(e.yaw, 0.0, 1e-15);
  EXPECT_NEAR(e.pitch, 0.0, 1e-15);
}

TEST(YawPitchRoll, MatrixIsYawThenPitchThenRollAboutTheMovingAxes) {
  const YawPitchRoll e{0.7, -0.4, 2.1};
  const Mat3 sequence = (Eigen::AngleAxisd(e.yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(e.pitch, Vec3::UnitY()) *
                         Eigen::AngleAxisd(e.roll, Vec3::UnitX()))
                            .toRotationMatrix();
  EXPECT_LT((RotationFromYawPitchRoll(e) - sequence).norm(), 1e-15);
  EXPECT_LT((QuaternionFromYawPitchRoll(e).toRotationMatrix() - sequence).norm(), 1e-15);
  // Report eq 28, entry by entry for the two entries eq II-2 garbles.
  const double cps = std::cos(e.yaw), sps = std::sin(e.yaw), sth = std::sin(e.pitch);
  const double cph = std::cos(e.roll), sph = std::sin(e.roll);
  EXPECT_NEAR(RotationFromYawPitchRoll(e)(0, 1), sph * sth * cps - cph * sps, 1e-15);
  EXPECT_NEAR(RotationFromYawPitchRoll(e)(1, 2), cph * sth * sps - sph * cps, 1e-15);
}

TEST(YawPitchRoll, RoundTripOverRandomAttitudes) {
  std::mt19937_64 rng(20240611);
  for (int i = 0; i < 2000; ++i) {
    const YawPitchRoll e{Uniform(rng, -kPi, kPi), Uniform(rng, -0.499 * kPi, 0.499 * kPi), Uniform(rng, -kPi, kPi)};
    const YawPitchRoll back = YawPitchRollFromRotation(RotationFromYawPitchRoll(e));
    EXPECT_NEAR(back.yaw, e.yaw, 1e-12);
    EXPECT_NEAR(back.pitch, e.pitch, 1e-12);
    EXPECT_NEAR(back.roll, e.roll, 1e-12);
  }
}

TEST(YawPitchRoll, GimbalLockReturnsAnEquivalentRotation) {
  for (const double pitch : {kPi / 2.0, -kPi / 2.0}) {
    const Mat3 r = RotationFromYawPitchRoll({0.5, pitch, -0.3});
    const YawPitchRoll back = YawPitchRollFromRotation(r);
    EXPECT_DOUBLE_EQ(back.pitch, pitch);
    EXPECT_EQ(back.roll, 0.0);
    EXPECT_LT((RotationFromYawPitchRoll(back) - r).norm(), 1e-12);
  }
}

// Eq II-1 checked against the kinematics it encodes: with (ψ̇, θ̇, φ̇) from the body rates, the
// angles' rotation must satisfy R_AB' dR_AB/dt = [w_AB_B]x (finite differences).
TEST(YawPitchRollRates, ReproduceTheBodyRatesThroughTheRotationMatrix) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 200; ++i) {
    const YawPitchRoll e{Uniform(rng, -kPi, kPi), Uniform(rng, -1.4, 1.4), Uniform(rng, -kPi, kPi)};
    const Vec3 w(Uniform(rng, -3.0, 3.0), Uniform(rng, -3.0, 3.0), Uniform(rng, -3.0, 3.0));
    const Vec3 rates = CalcYawPitchRollRates(e, w);
    const double h = 1e-6;
    auto at = [&](double s) {
      return RotationFromYawPitchRoll({e.yaw + s * rates(0), e.pitch + s * rates(1), e.roll + s * rates(2)});
    };
    const Mat3 w_cross = RotationFromYawPitchRoll(e).transpose() * (at(h) - at(-h)) / (2.0 * h);
    EXPECT_LT((Vec3(w_cross(2, 1), w_cross(0, 2), w_cross(1, 0)) - w).norm(), 1e-7 * (1.0 + rates.norm()));
  }
}

}  // namespace
}  // namespace storesep::dynamics
