// Verification of the horseshoe vortex (report eq 8-14) against direct numerical Biot-Savart
// quadrature along its three legs, and of the core, the image and the batched kernels.
#include "engine/flow/horseshoe_vortex.hpp"

#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <functional>
#include <numbers>
#include <random>
#include <vector>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "tests/flow/portable_uniform.hpp"

// Counts heap allocations so that the batched kernels can be shown to make none. Eigen and
// operator new both allocate through malloc; glibc's __libc_malloc is the real allocator.
// Sanitizer runtimes own malloc themselves, so there the count is not taken.
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__) && defined(__GLIBC__)
#define STORESEP_COUNT_MALLOC 1
namespace {
std::atomic<long> g_malloc_calls{0};
}
extern "C" void* __libc_malloc(std::size_t size);
extern "C" void* malloc(std::size_t size) {
  g_malloc_calls.fetch_add(1, std::memory_order_relaxed);
  return __libc_malloc(size);
}
#endif

namespace storesep::flow {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

using Uniform = testing::PortableUniform;

using Integrand = std::function<double(double)>;

double Integrate(const Integrand& f, double a, double b) {
  return boost::math::quadrature::gauss_kronrod<double, 61>::integrate(f, a, b, 15, 1e-12);
}

// Biot-Savart element (1/4 pi) t x (p - q) / |p - q|^3 for a unit vortex along t through q.
Vec3 Element(const Vec3& t, const Vec3& q, const Vec3& p) {
  const Vec3 r = p - q;
  return t.cross(r) / (4.0 * kPi * std::pow(r.norm(), 3));
}

// Each component is integrated as (f_c + 2|f|) - 2|f|, an integrand of at least |f|: a component that is zero up to roundoff
// then converges to a tolerance relative to the vector's size instead of its own.
Vec3 IntegrateVector(const std::function<Vec3(double)>& f, double a, double b) {
  const double magnitude = Integrate([&](double l) { return f(l).norm(); }, a, b);
  Vec3 v;
  for (int c = 0; c < 3; ++c) {
    v(c) = Integrate([&](double l) {
             const Vec3 fl = f(l);
             return fl(c) + 2.0 * fl.norm();
           }, a, b) - 2.0 * magnitude;
  }
  return v;
}

// Finite leg from a to b, split at the foot of the perpendicular from p.
Vec3 QuadratureSegment(const Vec3& a, const Vec3& b, const Vec3& p) {
  const double length = (b - a).norm();
  const Vec3 t = (b - a) / length;
  const double foot = std::clamp(t.dot(p - a), 0.0, length);
  const auto f = [&](double l) { return Element(t, a + l * t, p); };
  Vec3 v = Vec3::Zero();
  if (foot > 0.0) v += IntegrateVector(f, 0.0, foot);
  if (foot < length) v += IntegrateVector(f, foot, length);
  return v;
}

// Semi-infinite leg along -x from vertex, vorticity along `sense` (+-x). Beyond the foot of the
// perpendicular the variable change l = foot + c tau / (1 - tau) maps [foot, inf) onto [0, 1).
Vec3 QuadratureTrailing(const Vec3& vertex, double sense, const Vec3& p) {
  const Vec3 t(sense, 0.0, 0.0);
  const auto f = [&](double l) { return Element(t, vertex - l * Vec3::UnitX(), p); };
  const double foot = std::max(0.0, vertex.x() - p.x());
  const double c = std::max(std::hypot(p.y() - vertex.y(), p.z() - vertex.z()), 1e-3);
  Vec3 v = Vec3::Zero();
  if (foot > 0.0) v += IntegrateVector(f, 0.0, foot);
  v += IntegrateVector(
      [&](double tau) -> Vec3 { return f(foot + c * tau / (1.0 - tau)) * (c / ((1.0 - tau) * (1.0 - tau))); }, 0.0, 1.0);
  return v;
}

Vec3 QuadratureHorseshoe(const Horseshoe& h, const Vec3& p) {
  return QuadratureSegment(h.p_start_I, h.p_end_I, p) + QuadratureTrailing(h.p_end_I, -1.0, p) +
         QuadratureTrailing(h.p_start_I, +1.0, p);
}

// Field points: a box around the element, points close to each leg (1 %-5 % of the span),
// points far ahead, far behind and well off the element plane.
std::vector<Vec3> FieldPoints(const Horseshoe& h, Uniform& rng) {
  const Vec3 a = h.p_start_I, b = h.p_end_I, mid = 0.5 * (a + b);
  const double span = (b - a).norm();
  std::vector<Vec3> points;
  for (int k = 0; k < 40; ++k) {
    points.push_back(mid + Vec3(rng(-3, 3), rng(-3, 3), rng(-3, 3)) * span);
  }
  const auto near = [&](const Vec3& on_leg, const Vec3& leg_direction) -> Vec3 {
    Vec3 n = rng.Direction();
    n = (n - n.dot(leg_direction) * leg_direction).normalized();
    return on_leg + rng(0.01, 0.05) * span * n;
  };
  for (int k = 0; k < 12; ++k) {
    points.push_back(near(a + rng(0.05, 0.95) * (b - a), (b - a).normalized()));
    points.push_back(near(a - rng(0.05, 5.0) * span * Vec3::UnitX(), Vec3::UnitX()));
    points.push_back(near(b - rng(0.05, 5.0) * span * Vec3::UnitX(), Vec3::UnitX()));
  }
  for (int k = 0; k < 8; ++k) {
    points.push_back(mid + Vec3(rng(5, 30), rng(-2, 2), rng(-2, 2)) * span);    // ahead
    points.push_back(mid + Vec3(rng(-60, -5), rng(-2, 2), rng(-2, 2)) * span);  // behind
    points.push_back(mid + Vec3(rng(-2, 2), rng(-2, 2), rng(2, 6)) * span);     // below
  }
  return points;
}

struct Case {
  const char* name;
  Horseshoe horseshoe;
  double half_span, sweep, dihedral;  // report parameters of eq 10-12 (NaN: not a report case)
  Vec3 center;
};

std::vector<Case> ReportCases() {
  const double dihedral = 12.0 * kDeg;
  const double chordal_sweep = ChordalSweepFromPlanformSweep(35.0 * kDeg, dihedral);
  const Vec3 wing(0.3, -1.2, 0.1), pylon(-0.5, -1.5, 0.35), mirror(1.0, -1.0, 1.0);
  const auto make = [](const char* name, const Vec3& c, double s, double psi, double phi) {
    return Case{name, MakeReportHorseshoe(c, s, psi, phi), s, psi, phi, c};
  };
  return {
      make("wing plane", wing, 0.4, 30.0 * kDeg, 0.0),
      make("dihedral plane", wing, 0.4, chordal_sweep, dihedral),
      make("right-panel image (eq 13)", wing.cwiseProduct(mirror), 0.4, -chordal_sweep, -dihedral),
      make("left pylon (eq 14)", pylon, 0.15, 20.0 * kDeg, -kPi / 2),
      make("right pylon (eq 14)", pylon.cwiseProduct(mirror), 0.15, -20.0 * kDeg, kPi / 2),
      make("forward-swept anhedral", wing, 0.25, -15.0 * kDeg, -8.0 * kDeg),
  };
}

TEST(HorseshoeVortex, Eq9ChordalSweepReproducesThePlanformSweep) {
  for (double phi : {0.0, 10.0 * kDeg, -25.0 * kDeg, 60.0 * kDeg}) {
    for (double psi_p : {0.0, 30.0 * kDeg, -45.0 * kDeg}) {
      const Horseshoe h = MakeReportHorseshoe(Vec3::Zero(), 1.0, ChordalSweepFromPlanformSweep(psi_p, phi), phi);
      const Vec3 leg = h.p_end_I - h.p_start_I;
      EXPECT_NEAR(std::atan2(leg.x(), leg.y()), psi_p, 1e-14) << "phi = " << phi;
      EXPECT_NEAR(std::atan2(leg.z(), leg.y()), phi, 1e-14);
    }
  }
}

TEST(HorseshoeVortex, KernelAndPrintedEq10To12MatchBiotSavartQuadrature) {
  Uniform rng(20240611);
  for (const Case& c : ReportCases()) {
    double worst_kernel = 0.0, worst_report = 0.0;
    for (const Vec3& p : FieldPoints(c.horseshoe, rng)) {
      const Vec3 reference = QuadratureHorseshoe(c.horseshoe, p);
      const Vec3 kernel = CalcHorseshoeVelocityPerUnitCirculation(c.horseshoe, p);
      const Vec3 report =
          CalcReportInfluenceFunctions(p - c.center, c.half_span, c.sweep, c.dihedral) / (4.0 * kPi);
      worst_kernel = std::max(worst_kernel, (kernel - reference).norm() / reference.norm());
      worst_report = std::max(worst_report, (report - reference).norm() / reference.norm());
    }
    EXPECT_LT(worst_kernel, 1e-10) << c.name;
    EXPECT_LT(worst_report, 1e-10) << c.name;
    std::printf("[ measured ] %-28s max rel. error vs quadrature: kernel %.1e, printed eq 10-12 %.1e\n", c.name,
                worst_kernel, worst_report);
  }
}

TEST(HorseshoeVortex, ImageIsTheMirrorWithReversedSenseGivingSymmetricLift) {
  const std::vector<Case> cases = ReportCases();
  const Horseshoe& left = cases[1].horseshoe;
  const Horseshoe image = RightPanelImage(left);
  // Eq 13: the image is the eq 10-12 horseshoe at the mirrored centre with -psi, -phi.
  EXPECT_LT((image.p_start_I - cases[2].horseshoe.p_start_I).norm(), 1e-15);
  EXPECT_LT((image.p_end_I - cases[2].horseshoe.p_end_I).norm(), 1e-15);
  const Eigen::Vector3d mirror(1.0, -1.0, 1.0);
  Uniform rng(7);
  for (int k = 0; k < 50; ++k) {
    const Vec3 p(rng(-2, 2), rng(-3, 3), rng(-1, 1));
    const Vec3 p_mirror = p.cwiseProduct(mirror);
    // Symmetric flow: u and w even in y, v odd, for the pair (left + image).
    const Vec3 pair = CalcHorseshoeVelocityPerUnitCirculation(left, p) + CalcHorseshoeVelocityPerUnitCirculation(image, p);
    const Vec3 pair_mirror =
        CalcHorseshoeVelocityPerUnitCirculation(left, p_mirror) + CalcHorseshoeVelocityPerUnitCirculation(image, p_mirror);
    EXPECT_LT((pair - pair_mirror.cwiseProduct(mirror)).norm(), 1e-13 * pair.norm());
  }
  // Both bound legs carry lift the same way: downwash (+z) behind each, between its trailing legs.
  const Vec3 behind_left = 0.5 * (left.p_start_I + left.p_end_I) - Vec3(20.0, 0.0, 0.0);
  const Vec3 behind_right = 0.5 * (image.p_start_I + image.p_end_I) - Vec3(20.0, 0.0, 0.0);
  EXPECT_GT(CalcHorseshoeVelocityPerUnitCirculation(left, behind_left).z(), 0.0);
  EXPECT_GT(CalcHorseshoeVelocityPerUnitCirculation(image, behind_right).z(), 0.0);
}

TEST(HorseshoeVortex, FarWakeDownwashIsTwiceThatInTheBoundLegPlane) {
  // Prandtl: in the transverse plane of an unswept bound leg the bound leg induces only u, and
  // the semi-infinite trailing legs induce half the downwash of the (doubly infinite) far wake.
  const Horseshoe h = MakeReportHorseshoe(Vec3(-1.0, -0.7, 0.2), 0.3, 0.0, 0.0);
  Uniform rng(3);
  for (int k = 0; k < 40; ++k) {
    Vec3 p(-1.0, rng(-1.6, 0.2), rng(-0.6, 1.0));
    if (std::abs(p.z() - 0.2) < 0.02) continue;
    const Vec3 near = CalcHorseshoeVelocityPerUnitCirculation(h, p);
    const Vec3 far = CalcHorseshoeVelocityPerUnitCirculation(h, p - Vec3(1e7, 0.0, 0.0));
    EXPECT_NEAR(2.0 * near.z(), far.z(), 1e-9 * std::abs(far.z()));
    EXPECT_NEAR(2.0 * near.y(), far.y(), 1e-9 * std::abs(far.y()) + 1e-15);
  }
  // Between the trailing legs the wake washes down (+z, report eq 12 sign) for Gamma > 0.
  EXPECT_GT(CalcHorseshoeVelocityPerUnitCirculation(h, Vec3(-1e6, -0.7, 0.2)).z(), 0.0);
  // A swept bound leg changes nothing far downstream: the trailing legs are where they were.
  const Horseshoe swept = MakeReportHorseshoe(Vec3(-1.0, -0.7, 0.2), 0.3, 40.0 * kDeg, 0.0);
  const Vec3 far_point(-1e6, -0.5, 0.4);
  const Vec3 v_swept = CalcHorseshoeVelocityPerUnitCirculation(swept, far_point);
  const Vec3 v_straight = CalcHorseshoeVelocityPerUnitCirculation(h, far_point);
  EXPECT_NEAR(v_swept.z(), v_straight.z(), 1e-9 * std::abs(v_straight.z()));
}

TEST(HorseshoeVortex, CoreKeepsTheVelocityFiniteOnEveryLegAndItsLine) {
  const double s = 0.15;
  for (double core : {0.0, kDefaultCoreFraction * 2.0 * s}) {
    const Horseshoe h = MakeReportHorseshoe(Vec3(-0.5, -1.5, 0.35), s, 20.0 * kDeg, -kPi / 2, core);
    const Vec3 a = h.p_start_I, b = h.p_end_I, t = (b - a).normalized();
    const std::vector<Vec3> on_lines = {a, b, a - 0.3 * t, b + 0.3 * t, a + Vec3(0.2, 0, 0), b + Vec3(0.2, 0, 0)};
    for (const Vec3& p : on_lines) {
      const Vec3 v = CalcHorseshoeVelocityPerUnitCirculation(h, p);
      EXPECT_TRUE(v.allFinite()) << "core " << core << " at " << p.transpose();
    }
    if (core > 0.0) {
      for (const Vec3& p : std::vector<Vec3>{0.5 * (a + b), a - Vec3(0.4, 0, 0), b - Vec3(0.4, 0, 0)}) {
        EXPECT_TRUE(CalcHorseshoeVelocityPerUnitCirculation(h, p).allFinite());
      }
    }
  }
}

TEST(HorseshoeVortex, CoreIsContinuousAcrossATrailingLegAndBounded) {
  // The lower trailing leg of a pylon element: where a store's upper surface sits.
  const double s = 0.15, core = kDefaultCoreFraction * 2.0 * s;
  const Horseshoe h = MakeReportHorseshoe(Vec3(-0.5, -1.5, 0.35), s, 20.0 * kDeg, -kPi / 2, core);
  const Vec3 on_leg = h.p_start_I - Vec3(0.6, 0.0, 0.0);
  const double step = core / 1000.0;
  // An isolated cored line has |v| <= 1/(2 pi r_c sqrt 2) and slope <= 1/(2 pi r_c^2) at h = 0.
  const double max_slope = 1.0 / (2.0 * kPi * core * core);
  Vec3 previous = CalcHorseshoeVelocityPerUnitCirculation(h, on_leg - 3.0 * core * Vec3::UnitZ());
  double worst_slope = 0.0, largest = 0.0;
  for (double d = -3.0 * core + step; d <= 3.0 * core; d += step) {
    const Vec3 v = CalcHorseshoeVelocityPerUnitCirculation(h, on_leg + d * Vec3::UnitZ());
    worst_slope = std::max(worst_slope, (v - previous).norm() / step);
    largest = std::max(largest, v.norm());
    previous = v;
  }
  EXPECT_LT(worst_slope, 1.1 * max_slope);
  EXPECT_GT(worst_slope, 0.8 * max_slope);  // the core is really the size we asked for
  EXPECT_LT(largest, 1.2 / (2.0 * kPi * core * std::sqrt(2.0)));
}

TEST(HorseshoeVortex, CoredVelocityTendsToTheSingularOneOutsideTheCore) {
  const double s = 0.3, core = 0.01 * s;
  const Horseshoe singular = MakeReportHorseshoe(Vec3(0.0, -1.0, 0.0), s, 25.0 * kDeg, 5.0 * kDeg);
  Horseshoe cored = singular;
  cored.core_radius_m = core;
  const Vec3 bound = (singular.p_end_I - singular.p_start_I).normalized();
  const Vec3 on_bound = 0.5 * (singular.p_start_I + singular.p_end_I);
  const Vec3 on_trailing = singular.p_end_I - Vec3(2.0 * s, 0.0, 0.0);
  const std::vector<std::pair<Vec3, Vec3>> legs = {{on_bound, bound.cross(Vec3::UnitX()).normalized()},
                                                   {on_trailing, Vec3::UnitZ()}};
  for (const auto& [on_leg, normal] : legs) {
    for (double k : {2.0, 4.0, 8.0, 16.0}) {
      const Vec3 p = on_leg + k * core * normal;  // k core radii from the leg
      const Vec3 v0 = CalcHorseshoeVelocityPerUnitCirculation(singular, p);
      const Vec3 v1 = CalcHorseshoeVelocityPerUnitCirculation(cored, p);
      const double change = (v1 - v0).norm() / v0.norm();
      // Vatistas n = 2: 1 - 1/sqrt(1 + k^-4) ~ k^-4 / 2 of the nearby leg's contribution.
      EXPECT_LT(change, 0.7 * std::pow(k, -4.0)) << "k = " << k;
      EXPECT_GT(change, 0.3 * std::pow(k, -4.0)) << "k = " << k;
    }
  }
}

std::vector<Horseshoe> RandomHorseshoes(int n, Uniform& rng) {
  std::vector<Horseshoe> list;
  for (int j = 0; j < n; ++j) {
    const double phi = (j % 4 == 3) ? -kPi / 2 : rng(-0.3, 0.3);
    list.push_back(MakeReportHorseshoe(Vec3(rng(-1, 1), rng(-3, -0.2), rng(-0.3, 0.3)), rng(0.05, 0.3),
                                       rng(-0.5, 0.8), phi, rng(0.0, 0.02)));
  }
  return list;
}

Vec3Batch RandomPoints(int m, Uniform& rng) {
  Vec3Batch p(m);
  for (int i = 0; i < m; ++i) p.Set(i, Vec3(rng(-3, 2), rng(-4, 4), rng(-1, 2)));
  return p;
}

TEST(HorseshoeVortex, BatchedKernelAddsTheSumOfSingleHorseshoes) {
  Uniform rng(11);
  const std::vector<Horseshoe> list = RandomHorseshoes(13, rng);
  const HorseshoeSet set(list);
  Eigen::ArrayXd gamma(set.size());
  for (Eigen::Index j = 0; j < gamma.size(); ++j) gamma(j) = rng(-2.0, 3.0);
  for (int m : {1, 8, 37}) {
    const Vec3Batch p = RandomPoints(m, rng);
    for (Symmetry symmetry : {Symmetry::kNone, Symmetry::kWithRightPanelImage}) {
      Vec3Batch v(m);
      v.x.setConstant(1.0);
      v.y.setConstant(-2.0);
      v.z.setConstant(0.5);
      AddHorseshoeVelocity(set, gamma, p, symmetry, v);
      for (int i = 0; i < m; ++i) {
        Vec3 expected(1.0, -2.0, 0.5);
        for (std::size_t j = 0; j < list.size(); ++j) {
          expected += gamma(static_cast<Eigen::Index>(j)) * CalcHorseshoeVelocityPerUnitCirculation(list[j], p(i));
          if (symmetry == Symmetry::kWithRightPanelImage) {
            expected += gamma(static_cast<Eigen::Index>(j)) *
                        CalcHorseshoeVelocityPerUnitCirculation(RightPanelImage(list[j]), p(i));
          }
        }
        EXPECT_LT((v(i) - expected).norm(), 1e-13 * expected.norm()) << "m = " << m << ", i = " << i;
      }
    }
  }
}

TEST(HorseshoeVortex, InfluenceMatrixEntriesAreNormalWashPerUnitCirculation) {
  Uniform rng(5);
  const std::vector<Horseshoe> list = RandomHorseshoes(9, rng);
  const HorseshoeSet set(list);
  const Vec3Batch p = RandomPoints(19, rng);
  Vec3Batch n(19);
  for (int i = 0; i < 19; ++i) n.Set(i, rng.Direction());
  for (Symmetry symmetry : {Symmetry::kNone, Symmetry::kWithRightPanelImage}) {
    const Eigen::MatrixXd a = CalcNormalWashMatrix(set, p, n, symmetry);
    ASSERT_EQ(a.rows(), 19);
    ASSERT_EQ(a.cols(), 9);
    for (int i = 0; i < 19; ++i) {
      for (int j = 0; j < 9; ++j) {
        const double expected = CalcNormalWashPerUnitCirculation(list[static_cast<std::size_t>(j)], p(i), n(i), symmetry);
        EXPECT_NEAR(a(i, j), expected, 1e-13 * (std::abs(expected) + 1e-3));
      }
    }
  }
}

#ifdef STORESEP_COUNT_MALLOC
TEST(HorseshoeVortex, BatchedKernelDoesNotAllocate) {
  Uniform rng(2);
  const HorseshoeSet set(RandomHorseshoes(20, rng));
  const Vec3Batch p = RandomPoints(45, rng);
  Vec3Batch v(45);
  const Eigen::ArrayXd gamma = Eigen::ArrayXd::Ones(set.size());
  const long before = g_malloc_calls.load();
  AddHorseshoeVelocity(set, gamma, p, Symmetry::kWithRightPanelImage, v);
  const long after = g_malloc_calls.load();
  EXPECT_EQ(after - before, 0);
  // The counter itself works: an Eigen array of the same size does allocate.
  const Eigen::ArrayXd probe = Eigen::ArrayXd::Constant(45, 1.0);
  EXPECT_GT(g_malloc_calls.load(), after);
  EXPECT_EQ(probe.size(), 45);
  EXPECT_TRUE(v.x.allFinite() && v.y.allFinite() && v.z.allFinite());
}
#endif

}  // namespace
}  // namespace storesep::flow
