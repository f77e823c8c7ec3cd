// Sweep designs: grid order, zip pairing, Latin hypercube strata, Sobol net property.

#include <set>

#include <gtest/gtest.h>

#include "sweep/designs.hpp"
#include "sweep/sobol.hpp"

namespace storesep::sweep {
namespace {

using nlohmann::json;

SweepAxis Axis(const std::string& name, std::vector<json> values) { return {{name, name, ""}, std::move(values), 0, 0}; }

TEST(Designs, GridIsAFullFactorialWithTheFirstAxisSlowest) {
  SweepSpec sweep;
  sweep.axes = {Axis("mach", {0.4, 0.6}), Axis("alpha_deg", {0, 2, 4})};
  const auto points = ExpandDesign(sweep);
  ASSERT_EQ(points.size(), 6u);
  std::set<std::pair<double, double>> distinct;
  for (const auto& p : points) distinct.emplace(p[0].get<double>(), p[1].get<double>());
  EXPECT_EQ(distinct.size(), 6u);
  EXPECT_EQ(points[1][0], 0.4);
  EXPECT_EQ(points[1][1], 2);
  EXPECT_EQ(points[3][0], 0.6);
  EXPECT_EQ(points[3][1], 0);
}

TEST(Designs, ZipPairsTheIthValues) {
  SweepSpec sweep;
  sweep.design = DesignKind::kZip;
  sweep.axes = {Axis("mach", {0.4, 0.6, 0.8}), Axis("released_store", {"S1", "S2", "S3"})};
  const auto points = ExpandDesign(sweep);
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[2][0], 0.8);
  EXPECT_EQ(points[2][1], "S3");
}

TEST(Designs, NoAxesIsOnePoint) { EXPECT_EQ(ExpandDesign(SweepSpec{}).size(), 1u); }

TEST(Designs, LatinHypercubeHitsEveryStratumOnceInEveryDimension) {
  for (std::size_t n : {1u, 7u, 50u}) {
    const auto points = LatinHypercubePoints(n, 4, 99);
    for (std::size_t d = 0; d < 4; ++d) {
      std::vector<int> hits(n, 0);
      for (const auto& p : points) {
        ASSERT_GE(p[d], 0.0);
        ASSERT_LT(p[d], 1.0);
        ++hits[static_cast<std::size_t>(p[d] * static_cast<double>(n))];
      }
      for (std::size_t k = 0; k < n; ++k) EXPECT_EQ(hits[k], 1) << "n " << n << " dimension " << d << " stratum " << k;
    }
  }
  // A different seed permutes differently; the same seed reproduces.
  EXPECT_NE(LatinHypercubePoints(20, 2, 1), LatinHypercubePoints(20, 2, 2));
  EXPECT_EQ(LatinHypercubePoints(20, 2, 1), LatinHypercubePoints(20, 2, 1));
}

TEST(Designs, LatinHypercubeOverRangesMapsStrataIntoTheRange) {
  SweepSpec sweep;
  sweep.design = DesignKind::kLatinHypercube;
  sweep.points = 10;
  sweep.seed = 5;
  sweep.axes = {{{"mach", "mach", ""}, {}, 0.3, 0.8}};
  std::vector<int> hits(10, 0);
  for (const auto& p : ExpandDesign(sweep)) ++hits[static_cast<std::size_t>((p[0].get<double>() - 0.3) / 0.05)];
  for (int h : hits) EXPECT_EQ(h, 1);
}

// The first 2^m Sobol points form a (0, m, 2)-net in dimensions 1-2: every elementary box of
// area 2^-m holds exactly one point; every dimension alone is stratified into 2^m cells.
TEST(Designs, SobolPointsAreANet) {
  const int m = 6;
  const std::size_t n = std::size_t{1} << m;
  const auto points = SobolPoints(n, kSobolMaxDimensions);
  for (int a = 0; a <= m; ++a) {
    const int b = m - a;
    std::vector<int> hits(n, 0);
    for (const auto& p : points) {
      const auto i = static_cast<std::size_t>(p[0] * (1 << a));
      const auto j = static_cast<std::size_t>(p[1] * (1 << b));
      ++hits[(i << b) + j];
    }
    for (int h : hits) ASSERT_EQ(h, 1) << "boxes 2^-" << a << " x 2^-" << b;
  }
  for (std::size_t d = 0; d < kSobolMaxDimensions; ++d) {
    std::vector<int> hits(n, 0);
    for (const auto& p : points) ++hits[static_cast<std::size_t>(p[d] * static_cast<double>(n))];
    for (int h : hits) ASSERT_EQ(h, 1) << "dimension " << d;
  }
  // Known start of the sequence in dimension 2: 0, 1/2, 1/4, 3/4.
  EXPECT_EQ(points[1][1], 0.5);
  EXPECT_EQ(points[2][1], 0.25);
  EXPECT_EQ(points[3][1], 0.75);
}

}  // namespace
}  // namespace storesep::sweep
