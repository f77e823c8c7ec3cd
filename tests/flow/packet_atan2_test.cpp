// PacketAtan2 (engine/flow/packet_atan2.hpp) against long-double atan2 (x87 extended, 64-bit mantissa): every quadrant, both
// sides of the reduction points (|y| / |x| = 0.66 and 1), ratios from 1e-300 to 1e300, the axes.

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "engine/flow/packet_atan2.hpp"
#include "tests/flow/portable_uniform.hpp"

namespace storesep::flow {
namespace {

// |PacketAtan2 - atan2l| in units of the last place of the result (at least the ulp of the
// smallest normal number, so tiny results are not held to subnormal spacing).
double UlpError(double y, double x, double result) {
  const long double reference = std::atan2(static_cast<long double>(y), static_cast<long double>(x));
  const double ulp = std::max(std::abs(std::nextafter(static_cast<double>(reference), 0.0) - static_cast<double>(reference)),
                              std::numeric_limits<double>::min());
  return static_cast<double>(std::abs(static_cast<long double>(result) - reference)) / ulp;
}

std::vector<double> Evaluate(const std::vector<double>& y, const std::vector<double>& x) {
  std::vector<double> out(y.size());
  for (std::size_t begin = 0; begin < y.size(); begin += kPacketSize) {
    Packet py = Packet::Ones(), px = Packet::Ones();
    for (Eigen::Index k = 0; k < kPacketSize && begin + k < y.size(); ++k) {
      py(k) = y[begin + k];
      px(k) = x[begin + k];
    }
    const Packet r = PacketAtan2(py, px);
    for (Eigen::Index k = 0; k < kPacketSize && begin + k < y.size(); ++k) out[begin + k] = r(k);
  }
  return out;
}

TEST(PacketAtan2, AgreesWithLongDoubleAtan2ToTwoUlpsInEveryQuadrant) {
  testing::PortableUniform rng(5);
  std::vector<double> y, x;
  for (int i = 0; i < 200000; ++i) {
    const double angle = rng(-std::numbers::pi, std::numbers::pi);
    const double radius = std::pow(10.0, rng(-8.0, 8.0));
    y.push_back(radius * std::sin(angle));
    x.push_back(radius * std::cos(angle));
  }
  // Both sides of the reduction points, and extreme ratios.
  for (double ratio : {0.66, 1.0}) {
    for (int k = -20; k <= 20; ++k) {
      const double r = ratio + k * 1e-15;
      for (double sy : {1.0, -1.0}) {
        for (double sx : {1.0, -1.0}) {
          y.push_back(sy * r);
          x.push_back(sx);
          y.push_back(sy);
          x.push_back(sx * r);
        }
      }
    }
  }
  for (double tiny : {1e-300, 1e-200, 1e-100, 1e-20}) {
    for (double sy : {1.0, -1.0}) {
      for (double sx : {1.0, -1.0}) {
        y.push_back(sy * tiny);
        x.push_back(sx);
        y.push_back(sy);
        x.push_back(sx * tiny);
      }
    }
  }
  const std::vector<double> r = Evaluate(y, x);
  double worst = 0.0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    const double error = UlpError(y[i], x[i], r[i]);
    worst = std::max(worst, error);
    ASSERT_LE(error, 2.0) << "atan2(" << y[i] << ", " << x[i] << ") = " << r[i];
  }
  std::printf("[ measured ] worst error %.2f ulp over %zu arguments\n", worst, y.size());
}

TEST(PacketAtan2, AxesAndZeros) {
  const std::vector<double> y = {0.0, 0.0, 1.0, -1.0, 0.0, 3.0, -3.0, 0.0};
  const std::vector<double> x = {1.0, -1.0, 0.0, 0.0, 0.0, 3.0, -3.0, 2.5};
  const std::vector<double> r = Evaluate(y, x);
  const double pi = std::numbers::pi;
  const std::vector<double> expected = {0.0, pi, pi / 2, -pi / 2, 0.0, pi / 4, -3 * pi / 4, 0.0};
  for (std::size_t i = 0; i < y.size(); ++i) EXPECT_NEAR(r[i], expected[i], 4e-16 * std::abs(expected[i])) << i;
  // As libm, but for the sign of a zero y on the negative x axis (the caller's branch rule).
  EXPECT_EQ(Evaluate({-0.0}, {-1.0})[0], pi);
}

}  // namespace
}  // namespace storesep::flow
