#include "engine/dynamics/attitude.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace storesep::dynamics {

Mat3 RotationFromYawPitchRoll(const YawPitchRoll& angles) {
  const double cps = std::cos(angles.yaw), sps = std::sin(angles.yaw);
  const double cth = std::cos(angles.pitch), sth = std::sin(angles.pitch);
  const double cph = std::cos(angles.roll), sph = std::sin(angles.roll);
  Mat3 r;
  r << cth * cps, sph * sth * cps - cph * sps, cph * sth * cps + sph * sps,
       cth * sps, sph * sth * sps + cph * cps, cph * sth * sps - sph * cps,
       -sth, sph * cth, cph * cth;
  return r;
}

Eigen::Quaterniond QuaternionFromYawPitchRoll(const YawPitchRoll& angles) {
  return Eigen::AngleAxisd(angles.yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(angles.pitch, Vec3::UnitY()) *
         Eigen::AngleAxisd(angles.roll, Vec3::UnitX());
}

YawPitchRoll YawPitchRollFromRotation(const Mat3& R_AB) {
  const double sin_pitch = std::clamp(-R_AB(2, 0), -1.0, 1.0);
  YawPitchRoll angles;
  angles.pitch = std::asin(sin_pitch);
  // Below this, cos θ is within round-off of zero and atan2 of the first column is noise.
  constexpr double kGimbalLockCosine = 1e-12;
  const double cos_pitch = std::hypot(R_AB(0, 0), R_AB(1, 0));
  if (cos_pitch < kGimbalLockCosine) {
    // At θ = ±π/2 the (0,1), (1,1) entries are -sin(ψ ∓ φ), cos(ψ ∓ φ); set φ = 0.
    angles.pitch = std::copysign(std::numbers::pi / 2.0, sin_pitch);
    angles.yaw = std::atan2(-R_AB(0, 1), R_AB(1, 1));
    angles.roll = 0.0;
    return angles;
  }
  angles.yaw = std::atan2(R_AB(1, 0), R_AB(0, 0));
  angles.roll = std::atan2(R_AB(2, 1), R_AB(2, 2));
  return angles;
}

namespace {

// `angle` shifted by whole turns to lie within π of `reference`.
double NearestTurn(double angle, double reference) {
  const double turn = 2.0 * std::numbers::pi;
  return angle + turn * std::round((reference - angle) / turn);
}

YawPitchRoll NearestTurns(const YawPitchRoll& a, const YawPitchRoll& reference) {
  return {NearestTurn(a.yaw, reference.yaw), NearestTurn(a.pitch, reference.pitch), NearestTurn(a.roll, reference.roll)};
}

double SquaredDistance(const YawPitchRoll& a, const YawPitchRoll& b) {
  const double dy = a.yaw - b.yaw, dp = a.pitch - b.pitch, dr = a.roll - b.roll;
  return dy * dy + dp * dp + dr * dr;
}

}  // namespace

YawPitchRoll ContinuousYawPitchRoll(const Mat3& R_AB, const YawPitchRoll& previous) {
  YawPitchRoll principal = YawPitchRollFromRotation(R_AB);
  if (principal.roll == 0.0 && std::abs(principal.pitch) == std::numbers::pi / 2.0) {
    // Gimbal lock: only ψ − φ (θ = π/2) or ψ + φ (θ = −π/2) is defined; keep φ.
    principal.roll = previous.roll;
    principal.yaw += std::copysign(1.0, principal.pitch) * previous.roll;
  }
  const double pi = std::numbers::pi;
  const YawPitchRoll alternative{principal.yaw + pi, pi - principal.pitch, principal.roll + pi};
  const YawPitchRoll a = NearestTurns(principal, previous);
  const YawPitchRoll b = NearestTurns(alternative, previous);
  return SquaredDistance(b, previous) < SquaredDistance(a, previous) ? b : a;
}

Vec3 CalcYawPitchRollRates(const YawPitchRoll& angles, const Vec3& w_AB_B) {
  const double cph = std::cos(angles.roll), sph = std::sin(angles.roll);
  const double cth = std::cos(angles.pitch);
  const double q = w_AB_B.y(), r = w_AB_B.z();
  const double yaw_rate = (q * sph + r * cph) / cth;
  return {yaw_rate, q * cph - r * sph, w_AB_B.x() + yaw_rate * std::sin(angles.pitch)};
}

}  // namespace storesep::dynamics
