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

// Branch-continuous attitude histories (frames.md, "Attitude histories").
namespace storesep::dynamics {
namespace {

// Attitudes of a body turning at constant body rates w_B from `start`, every `dt` seconds: the
// exact rotation (the quaternion of the constant rotation vector), not an integration.
std::vector<Mat3> Tumble(const Mat3& start, const Vec3& w_B, double dt, int samples) {
  std::vector<Mat3> attitudes;
  for (int k = 0; k < samples; ++k) {
    const Vec3 turn = w_B * (k * dt);
    const Eigen::Quaterniond q_BkB0(Eigen::AngleAxisd(turn.norm(), turn.norm() > 0 ? turn.normalized() : Vec3::UnitX()));
    attitudes.push_back(start * q_BkB0.toRotationMatrix());
  }
  return attitudes;
}

std::vector<YawPitchRoll> ContinuousHistory(const std::vector<Mat3>& attitudes) {
  std::vector<YawPitchRoll> angles{YawPitchRollFromRotation(attitudes.front())};
  for (std::size_t k = 1; k < attitudes.size(); ++k) angles.push_back(ContinuousYawPitchRoll(attitudes[k], angles.back()));
  return angles;
}

TEST(ContinuousYawPitchRoll, APitchOverRunsPastNinetyAndOneEightyDegreesWithYawAndRollStill) {
  // 1 rad/s nose up for 4 s, sampled every 0.01 s: θ = t up to 229 degrees.
  const auto history = ContinuousHistory(Tumble(Mat3::Identity(), Vec3(0.0, 1.0, 0.0), 0.01, 401));
  for (std::size_t k = 0; k < history.size(); ++k) {
    const double t = 0.01 * static_cast<double>(k);
    ASSERT_NEAR(history[k].pitch, t, 1e-12) << "t = " << t;
    ASSERT_NEAR(history[k].yaw, 0.0, 1e-12) << "t = " << t;
    ASSERT_NEAR(history[k].roll, 0.0, 1e-12) << "t = " << t;
  }
  // The principal triplet jumps there: what the histories showed before.
  EXPECT_NEAR(std::abs(YawPitchRollFromRotation(Tumble(Mat3::Identity(), Vec3(0.0, 1.0, 0.0), 2.0, 2)[1]).yaw), kPi, 1e-12);
}

TEST(ContinuousYawPitchRoll, ARollThroughOneEightyDegreesContinues) {
  const auto history = ContinuousHistory(Tumble(Mat3::Identity(), Vec3(2.0, 0.0, 0.0), 0.01, 300));
  EXPECT_NEAR(history.back().roll, 2.0 * 2.99, 1e-12);  // 343 degrees, not -17
  EXPECT_NEAR(history.back().pitch, 0.0, 1e-12);
}

TEST(ContinuousYawPitchRoll, ACombinedTumbleMatchesTheQuaternionAndStaysContinuous) {
  const Mat3 start = RotationFromYawPitchRoll({0.2, -0.1, 0.05});
  const double dt = 0.005;
  const auto attitudes = Tumble(start, Vec3(0.4, 2.0, 1.2), dt, 1200);  // several turns of pitch and yaw
  const auto history = ContinuousHistory(attitudes);
  const double max_rate = Vec3(0.4, 2.0, 1.2).norm();
  double max_pitch = 0.0;
  for (std::size_t k = 0; k < history.size(); ++k) {
    ASSERT_LT((RotationFromYawPitchRoll(history[k]) - attitudes[k]).norm(), 1e-12) << k;
    max_pitch = std::max(max_pitch, std::abs(history[k].pitch));
    if (k == 0) continue;
    // Away from gimbal lock the Euler rates are bounded by the body rate over cos θ; a jump of
    // whole turns or a branch switch would be far larger than any step here.
    const double cos_pitch = std::max(std::cos(history[k].pitch), 0.05);
    const double bound = 1.5 * max_rate * dt / cos_pitch;
    ASSERT_LT(std::abs(history[k].yaw - history[k - 1].yaw), bound) << k;
    ASSERT_LT(std::abs(history[k].pitch - history[k - 1].pitch), bound) << k;
    ASSERT_LT(std::abs(history[k].roll - history[k - 1].roll), bound) << k;
  }
  EXPECT_GT(max_pitch, 1.0);
}

TEST(ContinuousYawPitchRoll, APitchYawTumbleThroughTheVerticalGivesBackItsOwnAngles) {
  // An attitude history made of quaternions from known continuous angles, θ from 0 to 2.5π: the
  // continuous triplet is exactly those angles (the principal triplet would flip ψ and φ by π
  // each time θ passes ±π/2).
  YawPitchRoll previous;
  for (int k = 0; k <= 500; ++k) {
    const double t = 0.01 * k;
    const YawPitchRoll generating{0.7 * t, 1.5 * t + 0.001, 0.3 * t};
    const Eigen::Quaterniond q_AB = Eigen::AngleAxisd(generating.yaw, Vec3::UnitZ()) *
                                    Eigen::AngleAxisd(generating.pitch, Vec3::UnitY()) *
                                    Eigen::AngleAxisd(generating.roll, Vec3::UnitX());
    const YawPitchRoll angles =
        k == 0 ? YawPitchRollFromRotation(q_AB.toRotationMatrix()) : ContinuousYawPitchRoll(q_AB.toRotationMatrix(), previous);
    ASSERT_NEAR(angles.yaw, generating.yaw, 1e-9) << "t = " << t;
    ASSERT_NEAR(angles.pitch, generating.pitch, 1e-9) << "t = " << t;
    ASSERT_NEAR(angles.roll, generating.roll, 1e-9) << "t = " << t;
    previous = angles;
  }
}

TEST(ContinuousYawPitchRoll, AtGimbalLockRollKeepsItsPreviousValue) {
  const YawPitchRoll previous{0.3, 1.5, 0.2};
  const Mat3 locked = RotationFromYawPitchRoll({0.35, kPi / 2.0, 0.25});
  const YawPitchRoll angles = ContinuousYawPitchRoll(locked, previous);
  EXPECT_LT((RotationFromYawPitchRoll(angles) - locked).norm(), 1e-12);
  EXPECT_NEAR(angles.roll, 0.2, 1e-12);
  EXPECT_NEAR(angles.yaw, 0.3, 1e-12);  // ψ − φ = 0.1 is what the rotation fixes
}

}  // namespace
}  // namespace storesep::dynamics
