#pragma once
// Frames: the packed 13-element trajectory state. Positions and velocities of the store moment
// center O are in the aircraft frame A; the quaternion is q_AB; body rates are in B.
//
// Layout: [p_AO_A (3), v_AO_A (3), q_AB as (w, x, y, z) (4), w_AB_B (3)], SI units.
// Allocation-free and reentrant: fixed-size types only, no virtual calls.

#include <array>
#include <cstddef>

#include "engine/common/vector_types.hpp"
#include "engine/dynamics/gravity.hpp"
#include "engine/dynamics/rigid_body.hpp"

namespace storesep::dynamics {

inline constexpr std::size_t kStateSize = 13;
using StateArray = std::array<double, kStateSize>;

/// Offsets of the blocks of StateArray.
struct StateIndex {
  static constexpr std::size_t kPosition = 0;
  static constexpr std::size_t kVelocity = 3;
  static constexpr std::size_t kQuaternion = 6;
  static constexpr std::size_t kAngularVelocity = 10;
};

/// Packs a state; the quaternion is stored as given (normalise before if needed).
StateArray PackState(const RigidBodyState& state);

/// Unpacks a state. The quaternion is projected onto the unit sphere, so an integrator's drift of
/// |q| (not a property of the exact flow, CalcQuaternionRate keeps q̇ ⊥ q) never scales R_AB.
/// A zero quaternion cannot be projected (Eigen returns it unchanged); the trajectory layer must
/// treat a non-finite or degenerate state as nonfinite_state.
RigidBodyState UnpackState(const StateArray& x);

/// Renormalises the quaternion block in place (for integrator wrappers between steps).
void NormalizeQuaternion(StateArray& x);

/// Packs a RigidBodyStateDerivative in the StateArray layout.
void PackDerivative(const RigidBodyStateDerivative& d, StateArray& dxdt);

/// Full state derivative dx/dt for the store (derived Newton-Euler about O, see rigid_body.hpp),
/// with the weight applied at the mass center (report eq 65, 67 corrected, 71) and the other
/// loads from `loads`.
///
/// @param loads  callable `BodyLoads(double t, const RigidBodyState& state)` returning the
///               non-gravitational force on the store and moment about O, both in B (aerodynamic,
///               ejector, ...); state.q_AB is normalised. Inlined: no virtual call.
/// @param g_A    gravitational acceleration in A, m/s^2 (CalcGravityInAircraftFrame)
template <class LoadsFn>
void CalcStateDerivative(const MassProperties& mass, const Vec3& g_A, const LoadsFn& loads,
                         const StateArray& x, StateArray& dxdt, double t) {
  const RigidBodyState state = UnpackState(x);
  const Mat3 R_AB = state.q_AB.toRotationMatrix();
  const BodyLoads total =
      CalcGravityLoads(mass, CalcGravityInBodyFrame(R_AB, g_A)) + static_cast<BodyLoads>(loads(t, state));
  PackDerivative(CalcRigidBodyStateDerivative(mass, state, total), dxdt);
}

/// Loads provider for free motion under gravity alone.
struct NoLoads {
  BodyLoads operator()(double /*t*/, const RigidBodyState& /*state*/) const { return {}; }
};

}  // namespace storesep::dynamics
