#include "engine/dynamics/rigid_body.hpp"

#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace storesep::dynamics {
namespace {

struct PointMass {
  double m;
  Vec3 p_O_B;  // from O, B axes
};

// An irregular cluster of point masses: its inertia is computed by direct summation, independently
// of the tensor and parallel-axis code under test.
std::vector<PointMass> Cluster() {
  return {{3.0, {0.9, 0.1, -0.2}}, {2.0, {-0.6, 0.3, 0.15}}, {1.5, {0.2, -0.5, 0.4}},
          {2.5, {-0.1, 0.2, -0.45}}, {1.0, {0.35, 0.45, 0.3}}};
}

double TotalMass(const std::vector<PointMass>& pts) {
  double m = 0.0;
  for (const auto& p : pts) m += p.m;
  return m;
}

Vec3 MassCenter(const std::vector<PointMass>& pts) {
  Vec3 s = Vec3::Zero();
  for (const auto& p : pts) s += p.m * p.p_O_B;
  return s / TotalMass(pts);
}

// Report eq II-36 integrals about the point `about` (B axes).
InertiaMomentsAndProducts ReportIntegrals(const std::vector<PointMass>& pts, const Vec3& about) {
  InertiaMomentsAndProducts r;
  for (const auto& pt : pts) {
    const Vec3 d = pt.p_O_B - about;
    r.ixx += pt.m * (d.y() * d.y() + d.z() * d.z());
    r.iyy += pt.m * (d.x() * d.x() + d.z() * d.z());
    r.izz += pt.m * (d.x() * d.x() + d.y() * d.y());
    r.ixy += pt.m * d.x() * d.y();
    r.ixz += pt.m * d.x() * d.z();
    r.iyz += pt.m * d.y() * d.z();
  }
  return r;
}

// H = Σ m d x (w x d) for a rigid cluster spinning at w about `about`.
Vec3 AngularMomentum(const std::vector<PointMass>& pts, const Vec3& about, const Vec3& w) {
  Vec3 h = Vec3::Zero();
  for (const auto& pt : pts) {
    const Vec3 d = pt.p_O_B - about;
    h += pt.m * d.cross(w.cross(d));
  }
  return h;
}

TEST(InertiaTensor, PositiveIntegralProductsGiveTheTensorOfTheAngularMomentum) {
  const auto pts = Cluster();
  const Vec3 w(0.3, -1.1, 0.7);
  const Mat3 j = InertiaTensorFrom(ReportIntegrals(pts, Vec3::Zero()));
  EXPECT_LT((j * w - AngularMomentum(pts, Vec3::Zero(), w)).norm(), 1e-13);
}

TEST(InertiaTensor, TensorEntrySignConventionFlipsTheProducts) {
  InertiaMomentsAndProducts r{2.0, 3.0, 4.0, 0.1, -0.2, 0.3, ProductOfInertiaSign::kPositiveIntegral};
  const Mat3 positive = InertiaTensorFrom(r);
  r.sign = ProductOfInertiaSign::kTensorEntry;
  const Mat3 entry = InertiaTensorFrom(r);
  EXPECT_DOUBLE_EQ(positive(0, 1), -0.1);
  EXPECT_DOUBLE_EQ(entry(0, 1), 0.1);
  EXPECT_DOUBLE_EQ(positive(0, 2), 0.2);
  EXPECT_DOUBLE_EQ(entry(1, 2), 0.3);
  EXPECT_DOUBLE_EQ(entry(2, 1), 0.3);
  EXPECT_DOUBLE_EQ(entry(1, 1), positive(1, 1));
}

TEST(MassProperties, ParallelAxisTransferMatchesDirectSummation) {
  const auto pts = Cluster();
  const double m = TotalMass(pts);
  const Vec3 c = MassCenter(pts);
  const Mat3 j_O = InertiaTensorFrom(ReportIntegrals(pts, Vec3::Zero()));
  const Mat3 j_C = InertiaTensorFrom(ReportIntegrals(pts, c));
  const MassProperties from_c = MassProperties::AboutCenterOfMass(m, c, j_C);
  const MassProperties from_o = MassProperties::AboutMomentCenter(m, c, j_O);
  EXPECT_LT((from_c.I_O_B() - j_O).norm(), 1e-13);
  EXPECT_LT((from_o.I_C_B() - j_C).norm(), 1e-13);
}

TEST(MassProperties, SpatialInertiaIsSymmetricAndGivesTheKineticEnergy) {
  const auto pts = Cluster();
  const MassProperties mp = MassProperties::AboutMomentCenter(
      TotalMass(pts), MassCenter(pts), InertiaTensorFrom(ReportIntegrals(pts, Vec3::Zero())));
  EXPECT_LT((mp.spatial_inertia() - mp.spatial_inertia().transpose()).norm(), 1e-15);
  const Vec3 v_O(2.0, -1.0, 0.5), w(0.4, 1.3, -0.8);
  double t_direct = 0.0;
  for (const auto& pt : pts) t_direct += 0.5 * pt.m * (v_O + w.cross(pt.p_O_B)).squaredNorm();
  Vec6 u;
  u << v_O, w;
  EXPECT_NEAR(0.5 * u.dot(mp.spatial_inertia() * u), t_direct, 1e-12 * t_direct);
}

TEST(MassProperties, RejectsUnphysicalInput) {
  const Mat3 j = Vec3(1.0, 2.0, 2.5).asDiagonal();
  try {
    MassProperties::AboutMomentCenter(-3.0, Vec3::Zero(), j);
    FAIL() << "negative mass accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "mass_kg = -3: must be finite and > 0");
  }
  Mat3 asymmetric = j;
  asymmetric(0, 1) = 0.1;
  EXPECT_THROW(MassProperties::AboutMomentCenter(1.0, Vec3::Zero(), asymmetric), std::invalid_argument);
  // Principal moments 1, 1, 3 violate I1 + I2 >= I3: no mass distribution has them.
  EXPECT_THROW(MassProperties::AboutCenterOfMass(1.0, Vec3::Zero(), Vec3(1.0, 1.0, 3.0).asDiagonal()),
               std::invalid_argument);
  // Physical about O, but the offset is so large that J_C = J_O + m [c]x^2 is not positive.
  EXPECT_THROW(MassProperties::AboutMomentCenter(10.0, Vec3(1.0, 0.0, 0.0), j), std::invalid_argument);
  EXPECT_THROW(MassProperties::AboutMomentCenter(1.0, Vec3(NAN, 0.0, 0.0), j), std::invalid_argument);
}

MassProperties AsymmetricStore() {
  const Mat3 r = Eigen::AngleAxisd(0.6, Vec3(0.3, 1.0, -0.4).normalized()).toRotationMatrix();
  const Mat3 j_C = r * Vec3(0.8, 9.0, 9.5).asDiagonal() * r.transpose();
  return MassProperties::AboutCenterOfMass(250.0, Vec3(-0.12, 0.03, 0.05), j_C);
}

// Newton about the mass center and Euler about the mass center, written without the coupled
// moment-center system: m a_C = F, J_C alpha + w x J_C w = M_O - c x F.
TEST(RigidBodyAccelerations, SatisfyNewtonAndEulerAboutTheMassCenter) {
  const MassProperties mp = AsymmetricStore();
  const Vec3& c = mp.p_OC_B();
  const std::array<Vec3, 3> rates{Vec3::Zero(), Vec3(3.0, -0.5, 1.2), Vec3(-0.2, 2.0, 0.7)};
  const std::array<BodyLoads, 3> loads{BodyLoads{{100.0, -40.0, 2500.0}, {30.0, -400.0, 60.0}},
                                       BodyLoads{{0.0, 0.0, 0.0}, {0.0, 0.0, 0.0}},
                                       BodyLoads{{-900.0, 120.0, -300.0}, {5.0, 75.0, -250.0}}};
  for (const Vec3& w : rates) {
    for (const BodyLoads& l : loads) {
      const RigidBodyAccelerations acc = CalcRigidBodyAccelerations(mp, w, l);
      const Vec3 a_C = acc.a_AO_B + acc.alpha_AB_B.cross(c) + w.cross(w.cross(c));
      EXPECT_LT((mp.mass() * a_C - l.f_B).norm(), 1e-10 * (1.0 + l.f_B.norm()));
      const Vec3 euler = mp.I_C_B() * acc.alpha_AB_B + w.cross(mp.I_C_B() * w);
      EXPECT_LT((euler - (l.m_O_B - c.cross(l.f_B))).norm(), 1e-10 * (1.0 + l.m_O_B.norm()));
    }
  }
}

TEST(RigidBodyAccelerations, ForceThroughTheMassCenterCausesNoRotation) {
  const MassProperties mp = AsymmetricStore();
  const Vec3 f(300.0, -20.0, 2400.0);
  const RigidBodyAccelerations acc = CalcRigidBodyAccelerations(mp, Vec3::Zero(), {f, mp.p_OC_B().cross(f)});
  EXPECT_LT(acc.alpha_AB_B.norm(), 1e-12);
  EXPECT_LT((acc.a_AO_B - f / mp.mass()).norm(), 1e-12);
}

TEST(RigidBodyAccelerations, CoupleAtRestLeavesTheMassCenterAtRest) {
  const MassProperties mp = AsymmetricStore();
  const Vec3 couple(10.0, 200.0, -50.0);
  const RigidBodyAccelerations acc = CalcRigidBodyAccelerations(mp, Vec3::Zero(), {Vec3::Zero(), couple});
  EXPECT_LT((acc.alpha_AB_B - mp.I_C_B().inverse() * couple).norm(), 1e-12);
  // O is then accelerated only because it swings about C.
  EXPECT_LT((acc.a_AO_B + acc.alpha_AB_B.cross(mp.p_OC_B())).norm(), 1e-12);
}

TEST(RigidBodyStateDerivative, SpinningCoastingBodyWithCentredMassDoesNotAccelerate) {
  // Principal axes, mass center at O, spin about a principal axis: the report's transport terms
  // w x v_O (eq II-15..18) would bend this straight path; the inertial acceleration must be zero.
  const MassProperties mp = MassProperties::AboutMomentCenter(100.0, Vec3::Zero(), Vec3(1.0, 8.0, 8.0).asDiagonal());
  RigidBodyState s;
  s.v_AO_A = Vec3(200.0, 5.0, -10.0);
  s.q_AB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vec3::UnitY()));
  s.w_AB_B = Vec3(20.0, 0.0, 0.0);
  const RigidBodyStateDerivative d = CalcRigidBodyStateDerivative(mp, s, {});
  EXPECT_EQ(d.v_AO_A, s.v_AO_A);
  EXPECT_LT(d.a_AO_A.norm(), 1e-12);
  EXPECT_LT(d.alpha_AB_B.norm(), 1e-12);
}

TEST(QuaternionRate, MatchesFiniteDifferenceOfConstantBodyRateRotation) {
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(1.1, Vec3(0.2, -0.7, 0.4).normalized()));
  const Vec3 w(0.9, -0.4, 1.7);
  // Constant body rate: q(t) = q0 ⊗ exp(w t / 2), the body-axis increment multiplying on the right.
  auto q_at = [&](double t) { return q0 * Eigen::Quaterniond(Eigen::AngleAxisd(w.norm() * t, w.normalized())); };
  const double h = 1e-5;
  const Eigen::Vector4d qp(q_at(h).w(), q_at(h).x(), q_at(h).y(), q_at(h).z());
  const Eigen::Vector4d qm(q_at(-h).w(), q_at(-h).x(), q_at(-h).y(), q_at(-h).z());
  const Eigen::Vector4d rate = CalcQuaternionRate(q0, w);
  EXPECT_LT((rate - (qp - qm) / (2.0 * h)).norm(), 1e-9);
  EXPECT_NEAR(rate.dot(Eigen::Vector4d(q0.w(), q0.x(), q0.y(), q0.z())), 0.0, 1e-15);
  // And it is the rate that makes R_AB' Ṙ_AB = [w]x, i.e. w is expressed in B.
  const Mat3 r_dot = (q_at(h).toRotationMatrix() - q_at(-h).toRotationMatrix()) / (2.0 * h);
  const Mat3 w_cross = q0.toRotationMatrix().transpose() * r_dot;
  EXPECT_LT((Vec3(w_cross(2, 1), w_cross(0, 2), w_cross(1, 0)) - w).norm(), 1e-8);
}

TEST(CrossMatrix, IsTheCrossProduct) {
  const Vec3 a(1.0, -2.0, 0.5), b(0.3, 0.8, -1.4);
  EXPECT_LT((CrossMatrix(a) * b - a.cross(b)).norm(), 1e-15);
}

}  // namespace
}  // namespace storesep::dynamics
