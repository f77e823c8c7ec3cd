#include "engine/dynamics/state_derivative.hpp"

#include <Eigen/Core>

namespace storesep::dynamics {
namespace {

Vec3 Get3(const StateArray& x, std::size_t at) { return {x[at], x[at + 1], x[at + 2]}; }

void Set3(StateArray& x, std::size_t at, const Vec3& v) {
  x[at] = v.x();
  x[at + 1] = v.y();
  x[at + 2] = v.z();
}

}  // namespace

StateArray PackState(const RigidBodyState& state) {
  StateArray x{};
  Set3(x, StateIndex::kPosition, state.p_AO_A);
  Set3(x, StateIndex::kVelocity, state.v_AO_A);
  x[StateIndex::kQuaternion] = state.q_AB.w();
  Set3(x, StateIndex::kQuaternion + 1, state.q_AB.vec());
  Set3(x, StateIndex::kAngularVelocity, state.w_AB_B);
  return x;
}

RigidBodyState UnpackState(const StateArray& x) {
  RigidBodyState state;
  state.p_AO_A = Get3(x, StateIndex::kPosition);
  state.v_AO_A = Get3(x, StateIndex::kVelocity);
  const std::size_t q = StateIndex::kQuaternion;
  state.q_AB = Eigen::Quaterniond(x[q], x[q + 1], x[q + 2], x[q + 3]).normalized();
  state.w_AB_B = Get3(x, StateIndex::kAngularVelocity);
  return state;
}

void NormalizeQuaternion(StateArray& x) {
  Eigen::Map<Eigen::Vector4d> q(x.data() + StateIndex::kQuaternion);
  q.normalize();
}

void PackDerivative(const RigidBodyStateDerivative& d, StateArray& dxdt) {
  Set3(dxdt, StateIndex::kPosition, d.v_AO_A);
  Set3(dxdt, StateIndex::kVelocity, d.a_AO_A);
  for (int i = 0; i < 4; ++i) dxdt[StateIndex::kQuaternion + static_cast<std::size_t>(i)] = d.q_dot_AB(i);
  Set3(dxdt, StateIndex::kAngularVelocity, d.alpha_AB_B);
}

}  // namespace storesep::dynamics
