// Verification of the source-strip far-field rules (source_strip_far_field.hpp) and of the batched
// strip field (source_strip_field.hpp): the rules' exactness degree against independent 2-D
// quadrature of polynomial moments, their error against the exact sheet at random points at and
// beyond the acceptance radius (asserting the stated bound), and the batched sum against the
// per-strip exact sheets.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <numbers>
#include <random>
#include <stdexcept>
#include <vector>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "engine/flow/source_strip.hpp"
#include "engine/flow/source_strip_far_field.hpp"
#include "engine/flow/source_strip_field.hpp"
#include "tests/flow/portable_uniform.hpp"

namespace storesep::flow {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

using Uniform = testing::PortableUniform;

// Shapes the engine lays out and harder ones: a swept wing strip (parallelogram), a tapered
// wing strip like the reference wing's (trapezoid, Jacobian varying spanwise), a pylon strip, a
// strip in a 10 deg dihedral plane, and a general convex quadrilateral (Jacobian varying both ways).
std::vector<SourceStrip> Strips() {
  SourceStrip dihedral = MakeWingSourceStrip({-2.5, 0.12, -10.0 * kDeg, -0.4, -1.4, 0.0}, -0.07);
  const double phi = 10.0 * kDeg;
  for (Vec3& q : dihedral.vertices_I) {
    q = Vec3(q.x(), std::cos(phi) * q.y() - std::sin(phi) * q.z(), std::sin(phi) * q.y() + std::cos(phi) * q.z());
  }
  const SourceStrip tapered{{Vec3(-6.2, -1.5, 0.1), Vec3(-6.9, -1.5, 0.1), Vec3(-6.85, -1.95, 0.1), Vec3(-6.2, -1.95, 0.1)}, 0.11};
  const SourceStrip general{{Vec3(0.0, 0.0, 0.0), Vec3(1.0, 0.1, 0.05), Vec3(1.3, 1.2, 0.2), Vec3(-0.2, 0.9, 0.1)}, 0.05};
  return {MakeWingSourceStrip({-3.0, 0.08, 30.0 * kDeg, -0.6, -2.0, 0.1}, 0.1),
          tapered,
          MakePylonSourceStrip({-3.2, 0.1, 15.0 * kDeg, 0.15, 0.45, -1.4}, -0.08),
          dihedral,
          general};
}

// The general quadrilateral above is planar only approximately; project it onto its mean plane.
SourceStrip Planar(SourceStrip s) {
  const auto& q = s.vertices_I;
  const Vec3 n = (q[2] - q[0]).cross(q[3] - q[1]).normalized();
  const Vec3 c = 0.25 * (q[0] + q[1] + q[2] + q[3]);
  for (Vec3& v : s.vertices_I) v -= n.dot(v - c) * n;
  return s;
}

double Integrate(const std::function<double(double)>& f, double a, double b) {
  return boost::math::quadrature::gauss_kronrod<double, 31>::integrate(f, a, b, 10, 1e-14);
}

// Integral of g over the sheet by adaptive Gauss-Kronrod on its two triangles (q0 q1 q2), (q0 q2 q3):
// independent of the bilinear map the rules use.
double IntegrateOverSheet(const SourceStrip& s, const std::function<double(const Vec3&)>& g) {
  const auto& q = s.vertices_I;
  double total = 0.0;
  for (const auto& [b, c] : {std::pair{q[1], q[2]}, std::pair{q[2], q[3]}}) {
    // p = q0 + u (b - q0) + (1 - u) w (c - q0) on [0, 1]^2, dA = twice_area (1 - u) du dw.
    const double twice_area = (b - q[0]).cross(c - q[0]).norm();
    total += twice_area * Integrate([&](double u) {
               return (1.0 - u) * Integrate([&](double w) { return g(q[0] + u * (b - q[0]) + (1.0 - u) * w * (c - q[0])); }, 0, 1);
             }, 0, 1);
  }
  return total;
}

TEST(SourceStripFarFieldRule, IntegratesEveryMonomialUpToItsDegreeAndNotTheNext) {
  const std::vector<SourceStrip> strips = Strips();
  for (std::size_t index = 0; index < strips.size(); ++index) {
    const SourceStrip s = Planar(strips[index]);
    for (int n = 1; n <= 4; ++n) {
      const SourceStripFarFieldRule rule = MakeSourceStripFarFieldRule(s, n);
      // The general quadrilateral (last) gets n + 1 points both ways, which gains a degree.
      ASSERT_EQ(rule.exact_degree, index + 1 == strips.size() ? 2 * n : 2 * n - 1);
      const Vec3& c = rule.center_I;
      const double a = rule.radius_m;
      double worst_exact = 0.0, worst_next = 0.0;
      for (int i = 0; i <= rule.exact_degree + 1; ++i) {
        for (int j = 0; i + j <= rule.exact_degree + 1; ++j) {
          for (int k = 0; i + j + k <= rule.exact_degree + 1; ++k) {
            const auto monomial = [&](const Vec3& p) {
              const Vec3 d = (p - c) / a;
              return std::pow(d.x(), i) * std::pow(d.y(), j) * std::pow(d.z(), k);
            };
            double by_rule = 0.0;
            for (std::size_t g = 0; g < rule.points_I.size(); ++g) by_rule += rule.weights_m2[g] * monomial(rule.points_I[g]);
            const double area_scale = IntegrateOverSheet(s, [](const Vec3&) { return 1.0; });
            const double error = std::abs(by_rule - IntegrateOverSheet(s, monomial)) / area_scale;
            (i + j + k <= rule.exact_degree ? worst_exact : worst_next) =
                std::max(i + j + k <= rule.exact_degree ? worst_exact : worst_next, error);
          }
        }
      }
      EXPECT_LT(worst_exact, 1e-12) << "n = " << n << ", strip " << index;
      // The degree is not claimed too low either: some monomial of degree D + 1 is missed.
      EXPECT_GT(worst_next, 1e-9) << "n = " << n << ", strip " << index;
    }
  }
}

TEST(SourceStripFarFieldRule, WeightsArePositiveAndSumToTheArea) {
  for (const SourceStrip& raw : Strips()) {
    const SourceStrip s = Planar(raw);
    const auto& q = s.vertices_I;
    const double area = 0.5 * ((q[1] - q[0]).cross(q[2] - q[0]).norm() + (q[2] - q[0]).cross(q[3] - q[0]).norm());
    for (int n = 1; n <= 6; ++n) {
      const SourceStripFarFieldRule rule = MakeSourceStripFarFieldRule(s, n);
      double sum = 0.0;
      for (double w : rule.weights_m2) {
        EXPECT_GT(w, 0.0);
        sum += w;
      }
      EXPECT_NEAR(sum, area, 1e-13 * area);
      for (const Vec3& v : q) EXPECT_LE((v - rule.center_I).norm(), rule.radius_m * (1.0 + 1e-15));
    }
  }
  const SourceStrip bow_tie{{Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)}, 1.0};
  EXPECT_THROW(MakeSourceStripFarFieldRule(bow_tie, 3), std::invalid_argument);
  EXPECT_THROW(MakeSourceStripFarFieldRule(Strips()[0], 0), std::invalid_argument);
}

TEST(SourceStripFarFieldRule, BoundIsTheSeriesAndTheAcceptanceRatioMeetsTheTolerance) {
  // D = 3, t = 0.05: 2 (1 + t)^3 / (1 - t) sum_{n >= 4} sqrt((n + 1)(n + 2)) t^n.
  double series = 0.0;
  for (int n = 4; n < 200; ++n) series += std::sqrt((n + 1.0) * (n + 2.0)) * std::pow(0.05, n);
  EXPECT_NEAR(FarFieldRelativeErrorBound(3, 0.05), 2.0 * std::pow(1.05, 3) / 0.95 * series, 1e-10 * series);
  EXPECT_EQ(FarFieldRelativeErrorBound(5, 0.0), 0.0);
  EXPECT_TRUE(std::isinf(FarFieldRelativeErrorBound(5, 1.0)));
  for (int degree : {1, 3, 5, 7, 9}) {
    for (double tolerance : {1e-3, 1e-5, 1e-8}) {
      const double t = FarFieldAcceptanceRatio(degree, tolerance);
      EXPECT_GT(t, 0.0);
      EXPECT_LE(FarFieldRelativeErrorBound(degree, t), tolerance);
      EXPECT_GT(FarFieldRelativeErrorBound(degree, t * (1.0 + 1e-9)), tolerance * (1.0 - 1e-6));
    }
  }
  EXPECT_THROW(FarFieldAcceptanceRatio(3, 0.0), std::invalid_argument);
}

// Velocity of a rule's point sources (per unit sigma times sigma, m/s).
Vec3 RuleVelocity(const SourceStripFarFieldRule& rule, double sigma, const Vec3& p) {
  Vec3 v = Vec3::Zero();
  for (std::size_t g = 0; g < rule.points_I.size(); ++g) {
    const Vec3 d = p - rule.points_I[g];
    v += sigma * rule.weights_m2[g] / (4.0 * kPi) * d / std::pow(d.norm(), 3);
  }
  return v;
}

TEST(SourceStripFarFieldRule, ErrorAgainstTheExactSheetStaysBelowTheBoundAtAndBeyondTheAcceptanceRadius) {
  constexpr double kRoundoff = 1e-13;
  Uniform rng(101);
  for (const SourceStrip& raw : Strips()) {
    const SourceStrip s = Planar(raw);
    for (int n = 1; n <= 5; ++n) {
      const SourceStripFarFieldRule rule = MakeSourceStripFarFieldRule(s, n);
      for (double tolerance : {1e-3, 1e-5}) {
        // The acceptance ratio of the rule's own (sharper) bound, at least that of the generic one.
        const double t_max = FarFieldAcceptanceRatio(rule, tolerance);
        EXPECT_GE(t_max, FarFieldAcceptanceRatio(rule.exact_degree, tolerance));
        double worst = 0.0, worst_over_bound = 0.0;
        for (int k = 0; k < 400; ++k) {
          // Half the points on the acceptance sphere itself, the rest out to four times it.
          const double t = k % 2 == 0 ? t_max : t_max / rng(1.0, 4.0);
          const Vec3 p = rule.center_I + rule.radius_m / t * rng.Direction();
          const Vec3 exact = CalcSourceStripVelocity(s, p);
          const double error = (RuleVelocity(rule, s.strength_mps, p) - exact).norm() / exact.norm();
          const double bound = FarFieldRuleRelativeErrorBound(rule, t);
          EXPECT_LE(bound, FarFieldRelativeErrorBound(rule.exact_degree, t) * (1.0 + 1e-12));
          worst = std::max(worst, error);
          // Both velocities carry roundoff of a few 1e-15 relative, above the bound far out.
          worst_over_bound = std::max(worst_over_bound, error / (bound + kRoundoff));
        }
        EXPECT_LE(worst, tolerance) << "n = " << n;
        EXPECT_LE(worst_over_bound, 1.0) << "n = " << n << ", tolerance " << tolerance << ", t_max " << t_max;
        if (n == 4 && tolerance == 1e-5) {
          std::printf("[ measured ] n = 4 rule, bound 1e-5 at t = %.3f (generic %.3f): worst relative error %.1e (%.1e of the bound)\n",
                      t_max, FarFieldAcceptanceRatio(rule.exact_degree, tolerance), worst, worst_over_bound);
        }
      }
    }
  }
}

// Field points around the strips: near (within a strip size, both sides, on the plane) and far.
Vec3Batch FieldPoints(const std::vector<SourceStrip>& strips, Uniform& rng, int per_strip) {
  std::vector<Vec3> points;
  for (const SourceStrip& s : strips) {
    const auto& q = s.vertices_I;
    const Vec3 c = 0.25 * (q[0] + q[1] + q[2] + q[3]);
    const double size = (q[2] - q[0]).norm();
    for (int k = 0; k < per_strip; ++k) {
      const double scale = k % 3 == 0 ? 0.7 : (k % 3 == 1 ? 3.0 : 30.0);
      points.push_back(c + scale * size * Vec3(rng(-1, 1), rng(-1, 1), rng(-1, 1)));
    }
    points.push_back(q[0] + 0.4 * (q[1] - q[0]) + 0.6 * (q[3] - q[0]));  // on the sheet: principal value
    points.push_back(q[0] + 1.7 * (q[1] - q[0]) + 0.5 * (q[3] - q[0]));  // in its plane, beside it
  }
  Vec3Batch p(static_cast<Eigen::Index>(points.size()));
  for (std::size_t i = 0; i < points.size(); ++i) p.Set(static_cast<Eigen::Index>(i), points[i]);
  return p;
}

TEST(SourceStripField, ExactPathIsTheSumOfTheExactSheets) {
  Uniform rng(7);
  std::vector<SourceStrip> strips;
  for (const SourceStrip& s : Strips()) strips.push_back(Planar(s));
  const Vec3Batch p = FieldPoints(strips, rng, 30);
  Vec3Batch v(p.size());
  v.x.setConstant(2.0);
  const SourceStripField field(strips, {.far_field_relative_tolerance = 0.0});
  field.AddExactVelocity(p, v);
  Vec3Batch v_default_path(p.size());
  field.AddVelocity(p, v_default_path);  // tolerance 0: the exact path too
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    Vec3 expected(2.0, 0.0, 0.0), magnitude = Vec3::Zero();
    for (const SourceStrip& s : strips) {
      const Vec3 vs = CalcSourceStripVelocity(s, p(i));
      expected += vs;
      magnitude += vs.cwiseAbs();
    }
    EXPECT_LT((v(i) - expected).norm(), 1e-12 * (magnitude.norm() + 2.0)) << "point " << i;
    EXPECT_EQ(v_default_path(i) + Vec3(2.0, 0.0, 0.0), v(i));
  }
  EXPECT_TRUE(std::isinf(field.AcceptanceRadius(0)));
}

TEST(SourceStripField, FarFieldPathErrsByAtMostTheToleranceTimesTheStripVelocities) {
  Uniform rng(11);
  std::vector<SourceStrip> strips;
  for (const SourceStrip& s : Strips()) strips.push_back(Planar(s));
  for (const SourceStrip& s : Strips()) strips.push_back(RightPanelImage(Planar(s)));
  const Vec3Batch p = FieldPoints(strips, rng, 60);
  for (double tolerance : {1e-4, 1e-6}) {
    const SourceStripField field(strips, {.far_field_relative_tolerance = tolerance, .far_field_points_per_direction = 4});
    Vec3Batch v(p.size()), v_exact(p.size());
    field.AddVelocity(p, v);
    field.AddExactVelocity(p, v_exact);
    int far_pairs = 0;
    double worst = 0.0;
    for (Eigen::Index i = 0; i < p.size(); ++i) {
      double sum_of_magnitudes = 0.0;
      for (Eigen::Index k = 0; k < field.size(); ++k) {
        sum_of_magnitudes += CalcSourceStripVelocity(strips[static_cast<std::size_t>(k)], p(i)).norm();
        far_pairs += (p(i) - field.Center(k)).norm() > field.AcceptanceRadius(k);
      }
      const double error = (v(i) - v_exact(i)).norm();
      EXPECT_LE(error, tolerance * sum_of_magnitudes + 1e-15) << "point " << i;
      worst = std::max(worst, error / sum_of_magnitudes);
    }
    // The far-field rules are used at all, and not everywhere.
    EXPECT_GT(far_pairs, p.size() * field.size() / 4);
    EXPECT_LT(far_pairs, p.size() * field.size());
    std::printf("[ measured ] tolerance %.0e: worst |error| / sum |v_k| %.1e, far pairs %d of %ld\n", tolerance, worst,
                far_pairs, static_cast<long>(p.size() * field.size()));
  }
}

// Each point takes its own rule per strip, so its velocity is the same bit for bit alone, in any
// batch and at any place in it (the kernel regroups a packet's points by rule level: a point
// scattered back to the wrong place, or summed with a neighbour's rule, shows here).
TEST(SourceStripField, FarFieldVelocityOfAPointDoesNotDependOnItsBatch) {
  Uniform rng(13);
  std::vector<SourceStrip> strips;
  for (const SourceStrip& s : Strips()) strips.push_back(Planar(s));
  for (const SourceStrip& s : Strips()) strips.push_back(RightPanelImage(Planar(s)));
  const Vec3Batch p = FieldPoints(strips, rng, 40);  // more than one block of 64 points
  ASSERT_GT(p.size(), 64);
  const SourceStripField field(strips, {.far_field_relative_tolerance = 1e-5, .far_field_points_per_direction = 4});
  Vec3Batch v(p.size());
  field.AddVelocity(p, v);
  // The same points in reverse order, and each one alone.
  Vec3Batch p_reversed(p.size()), v_reversed(p.size());
  for (Eigen::Index i = 0; i < p.size(); ++i) p_reversed.Set(p.size() - 1 - i, p(i));
  field.AddVelocity(p_reversed, v_reversed);
  int mixed_levels = 0;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    Vec3Batch one(1), v_one(1);
    one.Set(0, p(i));
    field.AddVelocity(one, v_one);
    EXPECT_EQ(v_one(0), v(i)) << "point " << i;
    EXPECT_EQ(v_reversed(p.size() - 1 - i), v(i)) << "point " << i;
    for (Eigen::Index k = 0; k < field.size(); ++k) mixed_levels += (p(i) - field.Center(k)).norm() > field.AcceptanceRadius(k);
  }
  // Far and near pairs both occur, so packets mix rule levels and the exact sheet.
  EXPECT_GT(mixed_levels, 0);
  EXPECT_LT(mixed_levels, p.size() * field.size());
}

TEST(SourceStripField, RejectsInvalidOptions) {
  const std::vector<SourceStrip> strips = {Strips()[0]};
  EXPECT_THROW(SourceStripField(strips, {.far_field_relative_tolerance = -1.0}), std::invalid_argument);
  EXPECT_THROW(SourceStripField(strips, {.far_field_points_per_direction = 0}), std::invalid_argument);
  EXPECT_THROW(SourceStripField(strips, {.far_field_points_per_direction = 9}), std::invalid_argument);
}

}  // namespace
}  // namespace storesep::flow
