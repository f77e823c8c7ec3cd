#include "engine/dynamics/state_derivative.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "engine/dynamics/attitude.hpp"
#include "engine/dynamics/gravity.hpp"

namespace storesep::dynamics {
namespace {

RigidBodyState SampleState() {
  RigidBodyState s;
  s.p_AO_A = Vec3(-4.0, 1.0, 2.0);
  s.v_AO_A = Vec3(0.5, -0.2, 5.0);
  s.q_AB = QuaternionFromYawPitchRoll({0.2, -0.3, 0.8});
  s.w_AB_B = Vec3(1.5, -0.4, 0.9);
  return s;
}

MassProperties SampleMass() {
  return MassProperties::AboutCenterOfMass(150.0, Vec3(0.1, -0.02, 0.03), Vec3(1.0, 12.0, 12.5).asDiagonal());
}

TEST(StateArray, PackUnpackRoundTrip) {
  const RigidBodyState s = SampleState();
  const StateArray x = PackState(s);
  EXPECT_EQ(x[StateIndex::kQuaternion], s.q_AB.w());
  EXPECT_EQ(x[StateIndex::kAngularVelocity + 2], s.w_AB_B.z());
  const RigidBodyState back = UnpackState(x);
  EXPECT_EQ(back.p_AO_A, s.p_AO_A);
  EXPECT_EQ(back.v_AO_A, s.v_AO_A);
  EXPECT_EQ(back.w_AB_B, s.w_AB_B);
  EXPECT_LT(back.q_AB.angularDistance(s.q_AB), 1e-15);
}

TEST(StateArray, UnpackProjectsTheQuaternionAndNormalizeRescalesIt) {
  StateArray x = PackState(SampleState());
  for (std::size_t i = 0; i < 4; ++i) x[StateIndex::kQuaternion + i] *= 1.01;
  EXPECT_NEAR(UnpackState(x).q_AB.norm(), 1.0, 1e-15);
  NormalizeQuaternion(x);
  double n2 = 0.0;
  for (std::size_t i = 0; i < 4; ++i) n2 += x[StateIndex::kQuaternion + i] * x[StateIndex::kQuaternion + i];
  EXPECT_NEAR(n2, 1.0, 1e-15);
}

TEST(StateDerivative, AddsTheWeightAtTheMassCenterToTheSuppliedLoads) {
  const MassProperties mp = SampleMass();
  const RigidBodyState s = SampleState();
  const Vec3 g_A = CalcGravityInAircraftFrame(0.1, -0.05);
  const BodyLoads aero{Vec3(-100.0, 20.0, -900.0), Vec3(5.0, -80.0, 12.0)};
  double seen_t = -1.0;
  auto loads = [&](double t, const RigidBodyState& st) {
    seen_t = t;
    EXPECT_NEAR(st.q_AB.norm(), 1.0, 1e-15);
    return aero;
  };
  StateArray dxdt{};
  CalcStateDerivative(mp, g_A, loads, PackState(s), dxdt, 0.25);
  EXPECT_EQ(seen_t, 0.25);
  const BodyLoads total = aero + CalcGravityLoads(mp, s.q_AB.toRotationMatrix().transpose() * g_A);
  const RigidBodyStateDerivative d = CalcRigidBodyStateDerivative(mp, s, total);
  for (int j = 0; j < 3; ++j) {
    EXPECT_DOUBLE_EQ(dxdt[StateIndex::kPosition + j], s.v_AO_A(j));
    EXPECT_NEAR(dxdt[StateIndex::kVelocity + j], d.a_AO_A(j), 1e-12);
    EXPECT_NEAR(dxdt[StateIndex::kAngularVelocity + j], d.alpha_AB_B(j), 1e-12);
  }
  // A scaled quaternion in the state changes neither the physics nor the tangency of q̇.
  StateArray x2 = PackState(s), dxdt2{};
  double q_dot_q = 0.0;
  for (std::size_t i = 0; i < 4; ++i) x2[StateIndex::kQuaternion + i] *= 3.0;
  CalcStateDerivative(mp, g_A, loads, x2, dxdt2, 0.25);
  for (std::size_t i = 0; i < 4; ++i) q_dot_q += dxdt2[StateIndex::kQuaternion + i] * x2[StateIndex::kQuaternion + i];
  for (std::size_t j = 3; j < 6; ++j) EXPECT_NEAR(dxdt2[j], dxdt[j], 1e-12);
  EXPECT_NEAR(q_dot_q, 0.0, 1e-14);
}

}  // namespace
}  // namespace storesep::dynamics
