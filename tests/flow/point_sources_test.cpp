#include "engine/flow/point_sources.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

namespace storesep::flow {
namespace {

constexpr double kPi = std::numbers::pi;

PointSourceSet ThreeSources() {
  Eigen::ArrayXd stations(3), strengths(3);
  stations << 0.1, 0.7, 1.9;
  strengths << 0.3, -0.1, -0.2;
  return PointSourceSet(Vec3(1.0, -2.0, 0.5), Vec3(-2.0, 0.5, 1.0), stations, strengths);
}

Vec3Batch RandomPoints(int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(-3.0, 3.0);
  Vec3Batch points(n);
  for (int i = 0; i < n; ++i) points.Set(i, Vec3(uniform(rng), uniform(rng), uniform(rng)));
  return points;
}

TEST(PointSourceSet, SingleSourceIsTheTextbookRadialField) {
  Eigen::ArrayXd stations(1), strengths(1);
  stations << 2.0;
  strengths << 4.0 * kPi;  // unit 1/(4 pi) factor: |v| = 1 / d^2
  const PointSourceSet source(Vec3::Zero(), Vec3(0.0, 0.0, 3.0), stations, strengths);
  EXPECT_NEAR((source.Axis() - Vec3::UnitZ()).norm(), 0.0, 1e-15);
  const Vec3 p(3.0, 0.0, 2.0);  // 3 m from the source along x
  const Vec3 v = source.InducedVelocity(p);
  EXPECT_NEAR(v.x(), 1.0 / 9.0, 1e-12);
  EXPECT_NEAR(v.y(), 0.0, 1e-15);
  EXPECT_NEAR(v.z(), 0.0, 1e-15);
  // Volume flux through a sphere around the source equals Q (Gauss), by midpoint quadrature.
  double flux = 0.0;
  const int n = 200;
  for (int i = 0; i < n; ++i) {
    const double theta = kPi * (i + 0.5) / n;
    for (int j = 0; j < 2 * n; ++j) {
      const double phi = kPi * (j + 0.5) / n;
      const Vec3 normal(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta));
      const double radius = 0.7;
      flux += source.InducedVelocity(Vec3(0, 0, 2.0) + radius * normal).dot(normal) * radius * radius *
              std::sin(theta) * (kPi / n) * (kPi / n);
    }
  }
  EXPECT_NEAR(flux, strengths(0), 1e-4 * strengths(0));
}

TEST(PointSourceSet, BatchedKernelAddsTheSameVelocityAsThePointwiseSum) {
  const PointSourceSet sources = ThreeSources();
  for (int n : {1, 63, 64, 65, 200}) {  // partial and full tiles
    const Vec3Batch points = RandomPoints(n, 7u + static_cast<unsigned>(n));
    Vec3Batch velocity(n);
    velocity.x.setConstant(1.0);  // the kernel must add, not overwrite
    sources.AddInducedVelocity(points, velocity);
    for (int i = 0; i < n; ++i) {
      Vec3 expected = Vec3(1.0, 0.0, 0.0);
      for (Eigen::Index k = 0; k < sources.size(); ++k) {
        const Vec3 p_k = sources.Origin() + sources.Stations()(k) * sources.Axis();
        const Vec3 d = points(i) - p_k;
        expected += sources.Strengths()(k) * d / (4.0 * kPi * std::pow(d.norm(), 3));
      }
      EXPECT_NEAR((velocity(i) - expected).norm(), 0.0, 1e-9 * expected.norm()) << "n = " << n << ", i = " << i;
    }
  }
}

TEST(PointSourceSet, VelocityIsTheGradientOfThePotential) {
  const PointSourceSet sources = ThreeSources();
  const Vec3 p(0.3, 1.1, -0.4);
  const double h = 1e-5;
  Vec3 gradient;
  for (int c = 0; c < 3; ++c) {
    const Vec3 e = h * Vec3::Unit(c);
    gradient(c) = (sources.Potential(p + e) - sources.Potential(p - e)) / (2.0 * h);
  }
  EXPECT_NEAR((gradient - sources.InducedVelocity(p)).norm(), 0.0, 1e-8);
}

TEST(PointSourceSet, PointOnASourceStaysFiniteAndRegularisationIsNegligibleElsewhere) {
  const PointSourceSet sources = ThreeSources();
  const Vec3 on_source = sources.Origin() + sources.Stations()(1) * sources.Axis();
  Vec3Batch points(2);
  points.Set(0, on_source);
  points.Set(1, on_source + Vec3(0.01, 0.0, 0.0));
  Vec3Batch velocity(2);
  sources.AddInducedVelocity(points, velocity);
  EXPECT_TRUE(velocity(0).allFinite());
  EXPECT_LT(velocity(0).norm(), 1.0);  // only the two other sources contribute
  const PointSourceSet unregularised(sources.Origin(), sources.Axis(), sources.Stations(), sources.Strengths(), 0.0);
  const Vec3 exact = unregularised.InducedVelocity(points(1));
  // The documented bound: relative change 1.5 (eps / d)^2 at distance d from the nearest source.
  const double bound = 1.5 * std::pow(sources.RegularisationLength() / 0.01, 2);
  EXPECT_LT((velocity(1) - exact).norm(), 1.05 * bound * exact.norm());
  EXPECT_GT((velocity(1) - exact).norm(), 0.5 * bound * exact.norm());
}

TEST(PointSourceSet, RejectsInvalidInput) {
  EXPECT_THROW(PointSourceSet(Vec3::Zero(), Vec3::Zero(), Eigen::ArrayXd::Zero(1), Eigen::ArrayXd::Zero(1)),
               std::invalid_argument);
  EXPECT_THROW(PointSourceSet(Vec3::Zero(), Vec3::UnitX(), Eigen::ArrayXd::Zero(2), Eigen::ArrayXd::Zero(1)),
               std::invalid_argument);
}

}  // namespace
}  // namespace storesep::flow
