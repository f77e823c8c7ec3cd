// The report's final equations of motion (App. II eq II-16..18, II-41..43) as transcribed,
// against the derived Newton-Euler system of rigid_body.hpp. Pins which printed terms are wrong:
// the sign of ȳqr in II-18, and the transport terms w x v_O carried into II-16..18 and II-41..43.

#include <gtest/gtest.h>

#include <Eigen/LU>

#include "engine/dynamics/attitude.hpp"
#include "engine/dynamics/rigid_body.hpp"

namespace storesep::dynamics {
namespace {

struct ReportVariant {
  bool fix_ii18_sign = false;       // II-18 prints +ȳqr where II-16, II-17 have -ȳqr
  bool drop_transport_terms = false;  // the (q ż0 - r ẏ0) ... terms of II-16..18 and II-41..43
};

struct Accelerations {
  Vec3 a_A;    // (ξ̈, η̈, ζ̈)
  Vec3 alpha;  // (ṗ, q̇, ṙ)
};

// Eq II-16..18 and II-41..43 exactly as printed (report sign convention for products, eq II-36),
// solved as a 6x6 linear system for (ξ̈, η̈, ζ̈, ṗ, q̇, ṙ).
Accelerations SolveReportSystem(double m, const Vec3& c, const InertiaMomentsAndProducts& in, const Mat3& A,
                                const Vec3& v_A, const Vec3& w, const BodyLoads& l, ReportVariant variant) {
  const double xb = c.x(), yb = c.y(), zb = c.z();
  const double p = w.x(), q = w.y(), r = w.z();
  const Vec3 vb = A.transpose() * v_A;  // eq 64
  const double xd = vb.x(), yd = vb.y(), zd = vb.z();
  const double tr = variant.drop_transport_terms ? 0.0 : 1.0;
  const double Ixx = in.ixx, Iyy = in.iyy, Izz = in.izz, Ixy = in.ixy, Ixz = in.ixz, Iyz = in.iyz;
  const double Fx = l.f_B.x(), Fy = l.f_B.y(), Fz = l.f_B.z();
  const double Mx = l.m_O_B.x(), My = l.m_O_B.y(), Mz = l.m_O_B.z();

  Eigen::Matrix<double, 6, 6> K = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b;
  const double gx = Fx / m + xb * (q * q + r * r) - yb * p * q - zb * p * r + tr * (-q * zd + r * yd);
  const double gy = Fy / m - xb * p * q + yb * (p * p + r * r) - zb * q * r + tr * (p * zd - r * xd);
  for (int i = 0; i < 3; ++i) {  // rows ξ, η, ζ: II-16, II-17, II-18
    const double ybqr = (i == 2 && !variant.fix_ii18_sign) ? +yb * q * r : -yb * q * r;
    const double gz = Fz / m - xb * p * r + ybqr + zb * (p * p + q * q) + tr * (q * xd - p * yd);
    K(i, i) = 1.0;
    K(i, 3) = yb * A(i, 2) - zb * A(i, 1);
    K(i, 4) = zb * A(i, 0) - xb * A(i, 2);
    K(i, 5) = xb * A(i, 1) - yb * A(i, 0);
    b(i) = gx * A(i, 0) + gy * A(i, 1) + gz * A(i, 2);
  }
  for (int i = 0; i < 3; ++i) {  // coefficients of ξ̈, η̈, ζ̈ in II-41..43: cos(k, ξ_i) = A(i, k)
    K(3, i) = m * (yb * A(i, 2) - zb * A(i, 1));
    K(4, i) = m * (zb * A(i, 0) - xb * A(i, 2));
    K(5, i) = m * (xb * A(i, 1) - yb * A(i, 0));
  }
  K.block<3, 3>(3, 3) << Ixx, -Ixy, -Ixz, -Ixy, Iyy, -Iyz, -Ixz, -Iyz, Izz;
  b(3) = Mx - r * q * (Izz - Iyy) + (q * q - r * r) * Iyz + p * (q * Ixz - r * Ixy) -
         tr * m * (yb * (p * yd - q * xd) - zb * (r * xd - p * zd));
  b(4) = My - r * p * (Ixx - Izz) + (r * r - p * p) * Ixz + q * (r * Ixy - p * Iyz) -
         tr * m * (zb * (q * zd - r * yd) - xb * (p * yd - q * xd));
  b(5) = Mz - p * q * (Iyy - Ixx) + (p * p - q * q) * Ixy + r * (p * Iyz - q * Ixz) -
         tr * m * (xb * (r * xd - p * zd) - yb * (q * zd - r * yd));
  const Eigen::Matrix<double, 6, 1> x = K.fullPivLu().solve(b);
  return {x.head<3>(), x.tail<3>()};
}

struct Case {
  double m = 230.0;
  Vec3 c{-0.11, 0.02, 0.03};
  InertiaMomentsAndProducts inertia{3.0, 26.0, 26.5, 0.3, -0.4, 0.15, ProductOfInertiaSign::kPositiveIntegral};
  Mat3 A = RotationFromYawPitchRoll({0.3, -0.4, 0.9});
  Vec3 v_A{1.5, -0.7, 6.0};
  Vec3 w{1.1, -2.3, 0.8};
  BodyLoads loads{{-300.0, 150.0, 1900.0}, {40.0, -650.0, 120.0}};

  MassProperties Mass() const { return MassProperties::AboutMomentCenter(m, c, InertiaTensorFrom(inertia)); }
  Accelerations Derived() const {
    const RigidBodyAccelerations acc = CalcRigidBodyAccelerations(Mass(), w, loads);
    return {A * acc.a_AO_B, acc.alpha_AB_B};
  }
  Accelerations Report(ReportVariant v) const { return SolveReportSystem(m, c, inertia, A, v_A, w, loads, v); }
};

double Difference(const Accelerations& a, const Accelerations& b) {
  return (a.a_A - b.a_A).norm() + (a.alpha - b.alpha).norm();
}

TEST(ReportAppendixII, CorrectedPrintedEquationsEqualTheDerivedSystem) {
  const Case k;
  EXPECT_LT(Difference(k.Report({.fix_ii18_sign = true, .drop_transport_terms = true}), k.Derived()), 1e-10);
}

TEST(ReportAppendixII, SignOfYbarQrInII18IsWrong) {
  Case k;
  k.v_A.setZero();  // isolate II-18: the transport terms vanish with v_O
  EXPECT_LT(Difference(k.Report({.fix_ii18_sign = true}), k.Derived()), 1e-10);
  EXPECT_GT(Difference(k.Report({.fix_ii18_sign = false}), k.Derived()), 1e-3);
}

TEST(ReportAppendixII, PrintedTransportTermsBendAStraightCoastingPath) {
  // Mass center at O, no products, no loads, a steady spin about the roll axis: the true motion
  // is rectilinear (ξ̈ = 0); the printed II-16..18 give -[A] (w x v_O).
  Case k;
  k.c.setZero();
  k.inertia = {2.0, 26.0, 26.0, 0.0, 0.0, 0.0, ProductOfInertiaSign::kPositiveIntegral};
  k.w = Vec3(15.0, 0.0, 0.0);
  k.loads = {};
  EXPECT_LT(k.Derived().a_A.norm(), 1e-12);
  const Accelerations printed = k.Report({.fix_ii18_sign = true});
  const Vec3 v_B = k.A.transpose() * k.v_A;
  EXPECT_LT((printed.a_A + k.A * k.w.cross(v_B)).norm(), 1e-10);
  EXPECT_GT(printed.a_A.norm(), 10.0);
}

}  // namespace
}  // namespace storesep::dynamics
