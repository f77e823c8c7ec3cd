// Verification of the integrated equations of motion against closed-form motions and conservation
// laws, with Boost.Odeint's dopri5 (dense output) over the 13-element StateArray.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>
#include <vector>

#include <boost/math/special_functions/jacobi_elliptic.hpp>
#include <boost/numeric/odeint.hpp>
#include <gtest/gtest.h>

#include "engine/dynamics/attitude.hpp"
#include "engine/dynamics/gravity.hpp"
#include "engine/dynamics/rigid_body.hpp"
#include "engine/dynamics/state_derivative.hpp"
#include "tests/dynamics/integration_support.hpp"

namespace storesep::dynamics {
namespace {

using testing::IntegrateDense;
using testing::Linspace;

constexpr double kTol = 1e-12;  // dopri5 absolute and relative tolerance for the accuracy tests

double RotationAngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

template <class Loads>
auto MakeRhs(const MassProperties& mp, const Vec3& g_A, const Loads& loads) {
  return [&mp, g_A, loads](const StateArray& x, StateArray& dxdt, double t) {
    CalcStateDerivative(mp, g_A, loads, x, dxdt, t);
  };
}

TEST(FreeFall, MomentCenterFollowsTheParabola) {
  const MassProperties mp = MassProperties::AboutMomentCenter(300.0, Vec3::Zero(), Vec3(2.0, 30.0, 31.0).asDiagonal());
  const Vec3 g_A = CalcGravityInAircraftFrame(0.08, -0.15);
  RigidBodyState s0;
  s0.p_AO_A = Vec3(-4.0, 2.0, 1.5);
  s0.v_AO_A = Vec3(1.0, -0.5, 6.0);
  s0.q_AB = QuaternionFromYawPitchRoll({0.1, -0.2, 0.3});
  const auto times = Linspace(0.0, 2.0, 21);
  const auto xs = IntegrateDense(MakeRhs(mp, g_A, NoLoads{}), PackState(s0), times, kTol, kTol);
  ASSERT_EQ(xs.size(), times.size());
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double t = times[i];
    const RigidBodyState s = UnpackState(xs[i]);
    EXPECT_LT((s.p_AO_A - (s0.p_AO_A + s0.v_AO_A * t + 0.5 * g_A * t * t)).norm(), 1e-10);
    EXPECT_LT((s.v_AO_A - (s0.v_AO_A + g_A * t)).norm(), 1e-10);
    EXPECT_LT(RotationAngleBetween(s.q_AB, s0.q_AB), 1e-12);
  }
}

TEST(SpinUp, ConstantCoupleAboutAPrincipalAxis) {
  // Mass center on the roll axis, 0.2 m aft of O: the roll axis stays principal about O.
  const double ixx_C = 1.5, m = 200.0, torque = 40.0;
  const MassProperties mp = MassProperties::AboutCenterOfMass(m, Vec3(-0.2, 0.0, 0.0), Vec3(ixx_C, 20.0, 21.0).asDiagonal());
  RigidBodyState s0;
  s0.p_AO_A = Vec3(1.0, 2.0, 3.0);
  s0.v_AO_A = Vec3(0.0, 0.0, 4.0);
  s0.q_AB = QuaternionFromYawPitchRoll({0.4, 0.25, -0.1});
  const BodyLoads couple{Vec3::Zero(), Vec3(torque, 0.0, 0.0)};
  auto loads = [couple](double, const RigidBodyState&) { return couple; };
  const auto times = Linspace(0.0, 2.0, 11);
  const auto xs = IntegrateDense(MakeRhs(mp, Vec3::Zero(), loads), PackState(s0), times, kTol, kTol);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double t = times[i];
    const RigidBodyState s = UnpackState(xs[i]);
    const double roll = 0.5 * torque / ixx_C * t * t;
    EXPECT_LT((s.w_AB_B - Vec3(torque / ixx_C * t, 0.0, 0.0)).norm(), 1e-9);
    const Eigen::Quaterniond expected = s0.q_AB * Eigen::AngleAxisd(roll, Vec3::UnitX());
    EXPECT_LT(RotationAngleBetween(s.q_AB, expected), 1e-9) << "t = " << t;
    // O lies on the spin axis through the mass center, so it coasts.
    EXPECT_LT((s.p_AO_A - (s0.p_AO_A + s0.v_AO_A * t)).norm(), 1e-9);
  }
}

// Asymmetric body: principal moments I1 < I2 < I3 about the mass center in a principal frame P,
// tilted into B (so B sees products of inertia), mass center offset from O.
struct TumblingBody {
  Vec3 principal{1.0, 2.0, 2.6};  // kg m^2
  Mat3 R_BP = testing::TiltedAxes();
  MassProperties mass = MassProperties::AboutCenterOfMass(
      10.0, Vec3(0.3, -0.1, 0.05), testing::TiltedAxes() * Vec3(1.0, 2.0, 2.6).asDiagonal() * testing::TiltedAxes().transpose());
  Vec3 w0_P{1.2, 0.0, 1.0};  // ω2(0) = 0; H^2 > 2 T I2: the Jacobi solution about axis 3, k^2 = 0.92

  RigidBodyState Initial() const {
    RigidBodyState s;
    s.p_AO_A = Vec3(-3.0, 1.0, 0.5);
    s.v_AO_A = Vec3(2.0, -1.0, 5.0);
    s.q_AB = QuaternionFromYawPitchRoll({0.3, -0.5, 1.0});
    s.w_AB_B = R_BP * w0_P;
    return s;
  }

  // Euler's equations about the mass center in P, torque-free (Landau & Lifshitz §37):
  // ω1 = A1 cn τ, ω2 = A2 sn τ, ω3 = A3 dn τ for H^2 > 2 T I2.
  Vec3 AnalyticRates_P(double t) const {
    const double i1 = principal(0), i2 = principal(1), i3 = principal(2);
    const double two_t = (principal.array() * w0_P.array().square()).sum();
    const double h2 = (principal.array().square() * w0_P.array().square()).sum();
    const double a1 = std::sqrt((two_t * i3 - h2) / (i1 * (i3 - i1)));
    const double a2 = std::sqrt((two_t * i3 - h2) / (i2 * (i3 - i2)));
    const double a3 = std::sqrt((h2 - two_t * i1) / (i3 * (i3 - i1)));
    const double rate = std::sqrt((i3 - i2) * (h2 - two_t * i1) / (i1 * i2 * i3));
    const double k = std::sqrt((i2 - i1) * (two_t * i3 - h2) / ((i3 - i2) * (h2 - two_t * i1)));
    double cn = 0.0, dn = 0.0;
    const double sn = boost::math::jacobi_elliptic(k, rate * t, &cn, &dn);
    return {a1 * cn, a2 * sn, a3 * dn};
  }
};

TEST(TorqueFree, AsymmetricBodyConservesEnergyAndAngularMomentum) {
  const TumblingBody body;
  const MassProperties& mp = body.mass;
  const RigidBodyState s0 = body.Initial();
  const double t0_energy = testing::KineticEnergy(mp, s0);
  const Vec3 h0 = testing::AngularMomentumAboutOriginA(mp, s0);
  const Vec3 p_C0 = testing::MassCenterPosition(mp, s0), v_C0 = testing::MassCenterVelocity(mp, s0);
  const auto times = Linspace(0.0, 2.0, 201);
  const auto xs = IntegrateDense(MakeRhs(mp, Vec3::Zero(), NoLoads{}), PackState(s0), times, kTol, kTol);
  double max_energy = 0.0, max_momentum = 0.0, max_rate = 0.0, max_cg = 0.0;
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const RigidBodyState s = UnpackState(xs[i]);
    max_energy = std::max(max_energy, std::abs(testing::KineticEnergy(mp, s) / t0_energy - 1.0));
    max_momentum = std::max(max_momentum, (testing::AngularMomentumAboutOriginA(mp, s) - h0).norm() / h0.norm());
    max_rate = std::max(max_rate, (body.R_BP.transpose() * s.w_AB_B - body.AnalyticRates_P(times[i])).norm());
    max_cg = std::max(max_cg, (testing::MassCenterPosition(mp, s) - (p_C0 + v_C0 * times[i])).norm());
  }
  std::printf("torque-free asymmetric, 2 s, tol %.0e: |dT/T| %.2e, |dH|/|H| %.2e, |w - Jacobi| %.2e rad/s, CG %.2e m\n",
              kTol, max_energy, max_momentum, max_rate, max_cg);
  EXPECT_LT(max_energy, 1e-9);
  EXPECT_LT(max_momentum, 1e-9);
  EXPECT_LT(max_rate, 1e-9);
  EXPECT_LT(max_cg, 1e-9);
  // Sanity: the motion really tumbles (ω2 reaches a large fraction of |ω|).
  double max_w2 = 0.0;
  for (const double t : times) max_w2 = std::max(max_w2, std::abs(body.AnalyticRates_P(t)(1)));
  EXPECT_GT(max_w2, 0.5);
}

TEST(TorqueFree, AxisymmetricBodyPrecessesAtTheEulerRates) {
  // Symmetry axis = P's axis 1 (a slender store: small roll inertia).
  const double ia = 0.4, it = 5.0;
  const Mat3 R_BP = testing::TiltedAxes();
  const MassProperties mp = MassProperties::AboutCenterOfMass(
      50.0, Vec3(-0.15, 0.02, 0.04), R_BP * Vec3(ia, it, it).asDiagonal() * R_BP.transpose());
  const Vec3 w0_P(6.0, 0.8, -0.5);
  RigidBodyState s0;
  s0.q_AB = QuaternionFromYawPitchRoll({-0.2, 0.1, 0.6});
  s0.w_AB_B = R_BP * w0_P;
  s0.v_AO_A = Vec3(0.5, 0.0, 3.0);
  const Vec3 h_C = s0.q_AB * (mp.I_C_B() * s0.w_AB_B);  // spin angular momentum, conserved
  const Vec3 axis0_A = s0.q_AB * (R_BP * Vec3::UnitX());
  const double body_rate = (it - ia) / it * w0_P(0);  // precession of ω about the axis, seen in B
  const double space_rate = h_C.norm() / it;         // precession of the axis about H, seen in A
  const auto times = Linspace(0.0, 2.0, 41);
  const auto xs = IntegrateDense(MakeRhs(mp, Vec3::Zero(), NoLoads{}), PackState(s0), times, kTol, kTol);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double t = times[i];
    const RigidBodyState s = UnpackState(xs[i]);
    const Vec3 w_P = R_BP.transpose() * s.w_AB_B;
    const double c = std::cos(body_rate * t), sn = std::sin(body_rate * t);
    const Vec3 expected_P(w0_P(0), w0_P(1) * c + w0_P(2) * sn, w0_P(2) * c - w0_P(1) * sn);
    EXPECT_LT((w_P - expected_P).norm(), 1e-9) << "t = " << t;
    const Vec3 axis_A = s.q_AB * (R_BP * Vec3::UnitX());
    const Vec3 expected_axis = Eigen::AngleAxisd(space_rate * t, h_C.normalized()) * axis0_A;
    EXPECT_LT((axis_A - expected_axis).norm(), 1e-9) << "t = " << t;
  }
}

TEST(GravityWithOffsetMassCenter, BodyFallsAsAWholeWithoutRotating) {
  const Mat3 R_BP = testing::TiltedAxes();
  const MassProperties mp = MassProperties::AboutCenterOfMass(
      400.0, Vec3(0.4, 0.1, -0.05), R_BP * Vec3(3.0, 40.0, 41.0).asDiagonal() * R_BP.transpose());
  const Vec3 g_A = CalcGravityInAircraftFrame(0.1, 0.05);
  RigidBodyState s0;
  s0.p_AO_A = Vec3(-5.0, 1.2, 0.8);
  s0.v_AO_A = Vec3(0.3, 0.0, 4.0);
  s0.q_AB = QuaternionFromYawPitchRoll({0.05, -0.3, 0.2});
  const Vec3 p_C0 = testing::MassCenterPosition(mp, s0);
  const Vec3 c_A = s0.q_AB * mp.p_OC_B();
  const auto times = Linspace(0.0, 2.0, 21);
  const auto xs = IntegrateDense(MakeRhs(mp, g_A, NoLoads{}), PackState(s0), times, kTol, kTol);
  for (std::size_t i = 0; i < xs.size(); ++i) {
    const double t = times[i];
    const RigidBodyState s = UnpackState(xs[i]);
    EXPECT_LT(s.w_AB_B.norm(), 1e-12);
    EXPECT_LT(RotationAngleBetween(s.q_AB, s0.q_AB), 1e-12);
    const Vec3 p_C = p_C0 + s0.v_AO_A * t + 0.5 * g_A * t * t;
    EXPECT_LT((s.p_AO_A - (p_C - c_A)).norm(), 1e-10);
  }
}

// A smooth, seeded load history: force and moment about the mass center as sums of sinusoids in
// time, plus a rate damping moment (state dependent, identical in both formulations).
struct LoadHistory {
  std::array<Vec3, 3> f_amp, m_amp, f_phase, m_phase;
  std::array<double, 3> freq{1.3, 3.1, 7.7};
  double damping = 2.0;  // N m s

  explicit LoadHistory(std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    auto u = [&rng]() { return static_cast<double>(rng() >> 11) * 0x1.0p-53 * 2.0 - 1.0; };
    for (int k = 0; k < 3; ++k) {
      f_amp[k] = 800.0 * Vec3(u(), u(), u());
      m_amp[k] = 150.0 * Vec3(u(), u(), u());
      f_phase[k] = 3.0 * Vec3(u(), u(), u());
      m_phase[k] = 3.0 * Vec3(u(), u(), u());
    }
  }
  Vec3 Force_B(double t) const {
    Vec3 f = Vec3::Zero();
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) f(j) += f_amp[k](j) * std::sin(freq[k] * t + f_phase[k](j));
    return f;
  }
  Vec3 MomentAboutC_B(double t, const Vec3& w_B) const {
    Vec3 m = -damping * w_B;
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) m(j) += m_amp[k](j) * std::cos(freq[k] * t + m_phase[k](j));
    return m;
  }
};

TEST(MomentCenterVersusMassCenter, SameMotionForARandomLoadHistory) {
  const Mat3 R_BP = testing::TiltedAxes();
  const Mat3 I_C_B = R_BP * Vec3(4.0, 45.0, 47.0).asDiagonal() * R_BP.transpose();
  const Vec3 c(0.35, -0.08, 0.12);
  const MassProperties about_o = MassProperties::AboutCenterOfMass(350.0, c, I_C_B);
  const MassProperties about_c = MassProperties::AboutMomentCenter(350.0, Vec3::Zero(), I_C_B);
  const Vec3 g_A = CalcGravityInAircraftFrame(0.05, 0.0);
  const LoadHistory history(42);
  auto loads_o = [&history, c](double t, const RigidBodyState& s) {
    const Vec3 f = history.Force_B(t);
    return BodyLoads{f, history.MomentAboutC_B(t, s.w_AB_B) + c.cross(f)};  // transfer to O
  };
  auto loads_c = [&history](double t, const RigidBodyState& s) {
    return BodyLoads{history.Force_B(t), history.MomentAboutC_B(t, s.w_AB_B)};
  };
  RigidBodyState s0;
  s0.p_AO_A = Vec3(-6.0, 1.5, 1.0);
  s0.v_AO_A = Vec3(0.5, 0.2, 3.0);
  s0.q_AB = QuaternionFromYawPitchRoll({0.1, 0.2, -0.3});
  s0.w_AB_B = Vec3(0.4, -1.0, 0.6);
  RigidBodyState s0_c = s0;
  s0_c.p_AO_A = testing::MassCenterPosition(about_o, s0);
  s0_c.v_AO_A = testing::MassCenterVelocity(about_o, s0);
  const auto times = Linspace(0.0, 2.0, 41);
  const auto xo = IntegrateDense(MakeRhs(about_o, g_A, loads_o), PackState(s0), times, kTol, kTol);
  const auto xc = IntegrateDense(MakeRhs(about_c, g_A, loads_c), PackState(s0_c), times, kTol, kTol);
  double max_rotation = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const RigidBodyState so = UnpackState(xo[i]), sc = UnpackState(xc[i]);
    EXPECT_LT((testing::MassCenterPosition(about_o, so) - sc.p_AO_A).norm(), 1e-9);
    EXPECT_LT((testing::MassCenterVelocity(about_o, so) - sc.v_AO_A).norm(), 1e-9);
    EXPECT_LT(RotationAngleBetween(so.q_AB, sc.q_AB), 1e-9);
    EXPECT_LT((so.w_AB_B - sc.w_AB_B).norm(), 1e-9);
    max_rotation = std::max(max_rotation, RotationAngleBetween(so.q_AB, s0.q_AB));
  }
  EXPECT_GT(max_rotation, 0.5);  // the history does move the store
}

TEST(QuaternionVersusEulerAngles, SameAttitudeAwayFromGimbalLock) {
  const TumblingBody body;
  const MassProperties& mp = body.mass;
  const Vec3 g_A = CalcGravityInAircraftFrame(0.05, 0.0);
  const LoadHistory history(7);
  auto loads = [&history, &mp](double t, const RigidBodyState& s) {
    const Vec3 f = 0.01 * history.Force_B(t);
    return BodyLoads{f, 0.01 * history.MomentAboutC_B(t, s.w_AB_B) + mp.p_OC_B().cross(f)};
  };
  RigidBodyState s0 = body.Initial();
  s0.q_AB = QuaternionFromYawPitchRoll({0.3, 0.2, 1.0});
  const auto times = Linspace(0.0, 2.0, 41);
  const auto xq = IntegrateDense(MakeRhs(mp, g_A, loads), PackState(s0), times, kTol, kTol);
  // The same dynamics with the report's angles integrated by eq II-1 in place of the quaternion:
  // state [p (3), v (3), ψ θ φ (3), w (3)] in the first 12 slots.
  auto euler_rhs = [&](const StateArray& x, StateArray& dxdt, double t) {
    const YawPitchRoll e{x[6], x[7], x[8]};
    RigidBodyState s;
    s.v_AO_A = Vec3(x[3], x[4], x[5]);
    s.w_AB_B = Vec3(x[9], x[10], x[11]);
    s.q_AB = Eigen::Quaterniond(RotationFromYawPitchRoll(e));
    const Mat3 R_AB = RotationFromYawPitchRoll(e);
    const BodyLoads total = CalcGravityLoads(mp, CalcGravityInBodyFrame(R_AB, g_A)) + loads(t, s);
    const RigidBodyAccelerations acc = CalcRigidBodyAccelerations(mp, s.w_AB_B, total);
    const Vec3 a_A = R_AB * acc.a_AO_B, rates = CalcYawPitchRollRates(e, s.w_AB_B);
    for (int j = 0; j < 3; ++j) {
      dxdt[j] = x[3 + j];
      dxdt[3 + j] = a_A(j);
      dxdt[6 + j] = rates(j);
      dxdt[9 + j] = acc.alpha_AB_B(j);
    }
    dxdt[12] = 0.0;
  };
  const YawPitchRoll e0 = YawPitchRollFromRotation(s0.q_AB.toRotationMatrix());
  StateArray x0e{};
  for (int j = 0; j < 3; ++j) {
    x0e[j] = s0.p_AO_A(j);
    x0e[3 + j] = s0.v_AO_A(j);
    x0e[9 + j] = s0.w_AB_B(j);
  }
  x0e[6] = e0.yaw;
  x0e[7] = e0.pitch;
  x0e[8] = e0.roll;
  const auto xe = IntegrateDense(euler_rhs, x0e, times, kTol, kTol);
  double max_pitch = 0.0, max_angle_change = 0.0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    const RigidBodyState s = UnpackState(xq[i]);
    const YawPitchRoll e{xe[i][6], xe[i][7], xe[i][8]};
    max_pitch = std::max(max_pitch, std::abs(e.pitch));
    max_angle_change = std::max(max_angle_change, s.q_AB.angularDistance(s0.q_AB));
    EXPECT_LT((s.q_AB.toRotationMatrix() - RotationFromYawPitchRoll(e)).norm(), 1e-9) << "t = " << times[i];
    EXPECT_LT((s.w_AB_B - Vec3(xe[i][9], xe[i][10], xe[i][11])).norm(), 1e-9);
    EXPECT_LT((s.p_AO_A - Vec3(xe[i][0], xe[i][1], xe[i][2])).norm(), 1e-9);
    const YawPitchRoll from_q = YawPitchRollFromRotation(s.q_AB.toRotationMatrix());
    EXPECT_NEAR(std::remainder(from_q.yaw - e.yaw, 2.0 * std::numbers::pi), 0.0, 1e-8);
    EXPECT_NEAR(from_q.pitch, e.pitch, 1e-8);
    EXPECT_NEAR(std::remainder(from_q.roll - e.roll, 2.0 * std::numbers::pi), 0.0, 1e-8);
  }
  EXPECT_LT(max_pitch, 1.3);            // precondition: well away from θ = ±π/2
  EXPECT_GT(max_angle_change, 1.0);     // and a large attitude change
}

// Rates of the tumbling body at t = 2 s after n fixed dopri5 steps.
double FixedStepRateError(int n) {
  const TumblingBody body;
  StateArray x = PackState(body.Initial());
  boost::numeric::odeint::runge_kutta_dopri5<StateArray> stepper;
  const double h = 2.0 / n;
  auto rhs = MakeRhs(body.mass, Vec3::Zero(), NoLoads{});
  for (int i = 0; i < n; ++i) stepper.do_step(rhs, x, i * h, h);
  const Vec3 w_P = body.R_BP.transpose() * UnpackState(x).w_AB_B;
  return (w_P - body.AnalyticRates_P(2.0)).norm();
}

double AdaptiveRateError(double tol) {
  const TumblingBody body;
  const auto xs = IntegrateDense(MakeRhs(body.mass, Vec3::Zero(), NoLoads{}), PackState(body.Initial()), {0.0, 2.0},
                                 tol, tol);
  return (body.R_BP.transpose() * UnpackState(xs.back()).w_AB_B - body.AnalyticRates_P(2.0)).norm();
}

TEST(IntegratorConvergence, FixedStepDopri5IsFifthOrder) {
  const std::array<int, 4> steps{16, 32, 64, 128};
  std::array<double, 4> err{};
  for (std::size_t i = 0; i < steps.size(); ++i) err[i] = FixedStepRateError(steps[i]);
  for (std::size_t i = 1; i < steps.size(); ++i) {
    const double order = std::log2(err[i - 1] / err[i]);
    std::printf("dopri5 fixed step: n %d -> %d, error %.3e -> %.3e, observed order %.2f\n", steps[i - 1], steps[i],
                err[i - 1], err[i], order);
    if (i >= 2) {
      EXPECT_GT(order, 4.5);
      EXPECT_LT(order, 5.5);
    }
  }
}

TEST(IntegratorConvergence, AdaptiveErrorFallsWithTheTolerance) {
  const std::array<double, 4> tols{1e-6, 1e-8, 1e-10, 1e-12};
  std::array<double, 4> err{};
  for (std::size_t i = 0; i < tols.size(); ++i) err[i] = AdaptiveRateError(tols[i]);
  for (std::size_t i = 1; i < tols.size(); ++i) {
    const double slope = std::log10(err[i - 1] / err[i]) / std::log10(tols[i - 1] / tols[i]);
    std::printf("dopri5 adaptive: tol %.0e -> %.0e, error %.3e -> %.3e, d log(err) / d log(tol) %.2f\n",
                tols[i - 1], tols[i], err[i - 1], err[i], slope);
    // Error per unit step control: the global error is proportional to the tolerance.
    EXPECT_GT(slope, 0.7);
    EXPECT_LT(slope, 1.4);
  }
}

}  // namespace
}  // namespace storesep::dynamics
