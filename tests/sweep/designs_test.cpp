// Sweep designs: grid order, zip pairing, Latin hypercube strata, Sobol net property and the
// stored Sobol sequence.

#include <cstdint>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "sweep/designs.hpp"
#include "sweep/hashing.hpp"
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

// Designs already run and stored must be reproduced exactly: the first 4,096 points in 10
// dimensions, hashed bit for bit, and a few of them written out, as the hand-written Joe-Kuo
// generator that preceded boost::random::sobol_engine produced them.
TEST(Designs, SobolPointsAreTheStoredSequence) {
  const auto points = SobolPoints(4096, 10);
  std::uint64_t hash = kFnvOffset;
  for (const auto& point : points) {
    for (double x : point) hash = HashDouble(x, hash);
  }
  EXPECT_EQ(HexOf(hash), "f3dd74d19947c515");
  const std::vector<double> origin(10, 0.0), half(10, 0.5);
  EXPECT_EQ(points[0], origin);
  EXPECT_EQ(points[1], half);
  EXPECT_EQ(points[5], (std::vector<double>{0x1.cp-1, 0x1.cp-1, 0x1p-3, 0x1.8p-2, 0x1.cp-1, 0x1.4p-1, 0x1.cp-1, 0x1.8p-2,
                                            0x1.8p-2, 0x1p-3}));
  EXPECT_EQ(points[100], (std::vector<double>{0x1.a8p-2, 0x1.08p-2, 0x1.8cp-1, 0x1.74p-1, 0x1.c4p-1, 0x1.7cp-1, 0x1.8p-6,
                                              0x1.e8p-2, 0x1.44p-1, 0x1.64p-1}));
  EXPECT_EQ(points[4095], (std::vector<double>{0x1p-12, 0x1.e1ep-1, 0x1.564p-2, 0x1.cdap-1, 0x1.e16p-1, 0x1.43p-4, 0x1.e62p-1,
                                               0x1.904p-2, 0x1.888p-3, 0x1.f88p-3}));
}

// Thousands of dimensions (Boost's Joe-Kuo table has 3,667): each one alone is a (0, m, 1)-net,
// its first 2^m points one in each cell of width 2^-m, starting 0, 1/2.
TEST(Designs, SobolPointsReachThousandsOfDimensions) {
  ASSERT_GE(kSobolMaxDimensions, std::size_t{3000});
  const std::size_t n = 32;
  const auto points = SobolPoints(n, kSobolMaxDimensions);
  ASSERT_EQ(points.size(), n);
  for (std::size_t d = 0; d < kSobolMaxDimensions; ++d) {
    ASSERT_EQ(points[0][d], 0.0) << "dimension " << d;
    ASSERT_EQ(points[1][d], 0.5) << "dimension " << d;
    std::vector<int> hits(n, 0);
    for (const auto& p : points) ++hits[static_cast<std::size_t>(p[d] * static_cast<double>(n))];
    for (int h : hits) ASSERT_EQ(h, 1) << "dimension " << d;
  }
  EXPECT_THROW(SobolPoints(n, kSobolMaxDimensions + 1), std::invalid_argument);
}

}  // namespace
}  // namespace storesep::sweep
