#pragma once
// Frames: rotations R_AB from the store body frame B to the aircraft frame A (v_A = R_AB v_B), and
// the report's yaw-pitch-roll angles of B relative to A (report fig 9, eq 27-28, App. II eq II-1).
//
// Signs: yaw ψ > 0 nose right, pitch θ > 0 nose up, roll φ > 0 right wing down; sequence yaw,
// pitch, roll, so R_AB = Rz(ψ) Ry(θ) Rx(φ). All functions are pure.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "engine/common/vector_types.hpp"

namespace storesep::dynamics {

/// Report orientation angles of the store, radians.
struct YawPitchRoll {
  double yaw = 0.0;    ///< ψ, about ζ first; > 0 nose right
  double pitch = 0.0;  ///< θ, about the once-rotated y; > 0 nose up; |θ| <= π/2
  double roll = 0.0;   ///< φ, about the store x last; > 0 right wing down
};

/// R_AB = Rz(ψ) Ry(θ) Rx(φ): report eq 28 (eq II-2 as transcribed lost the second terms of
/// entries (1,2), (1,3), (2,2), (2,3); eq 28 has them).
Mat3 RotationFromYawPitchRoll(const YawPitchRoll& angles);

/// Unit quaternion q_AB of RotationFromYawPitchRoll(angles).
Eigen::Quaterniond QuaternionFromYawPitchRoll(const YawPitchRoll& angles);

/// Inverse of RotationFromYawPitchRoll with ψ, φ in (-π, π], θ in [-π/2, π/2]. At θ = ±π/2 only
/// ψ ∓ φ is defined; roll is then returned as 0 and yaw carries the whole rotation.
YawPitchRoll YawPitchRollFromRotation(const Mat3& R_AB);

/// The Euler triplet of R_AB nearest `previous` (a triplet of this kind, unwrapped), for
/// histories sampled in time. An attitude has two triplets, (ψ, θ, φ) and (ψ + π, π − θ, φ + π);
/// of both, each angle shifted by whole turns to lie within π of `previous`, the one with the
/// smaller sum of squared differences is returned. Sample by sample this gives continuous angles:
/// in a pitch-over θ runs on past ±π/2 while ψ and φ stay put, and a roll through π continues to
/// 1.1π instead of jumping to −0.9π. At θ = ±π/2 exactly, φ keeps its previous value. The
/// samples must be close enough that no angle moves by π/2 or more between them.
YawPitchRoll ContinuousYawPitchRoll(const Mat3& R_AB, const YawPitchRoll& previous);

/// Euler-angle rates from body rates, report eq II-1 (derived independently: w_AB_B = φ̇ x̂ +
/// Rx(φ)' θ̇ ŷ + (Ry(θ) Rx(φ))' ψ̇ ẑ, inverted). Returns (ψ̇, θ̇, φ̇), rad/s. Singular at θ = ±π/2.
/// @param w_AB_B  (p, q, r), B axes, rad/s
Vec3 CalcYawPitchRollRates(const YawPitchRoll& angles, const Vec3& w_AB_B);

}  // namespace storesep::dynamics
