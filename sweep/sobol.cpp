#include "sweep/sobol.hpp"

#include <array>
#include <cstdint>
#include <stdexcept>

namespace storesep::sweep {
namespace {

struct DirectionEntry {
  unsigned s;
  unsigned a;
  std::array<std::uint32_t, 5> m;
};

// new-joe-kuo-6.21201, dimensions 2..10 (dimension 1 is the van der Corput sequence).
constexpr std::array<DirectionEntry, kSobolMaxDimensions - 1> kDirections = {{
    {1, 0, {1}},
    {2, 1, {1, 3}},
    {3, 1, {1, 3, 1}},
    {3, 2, {1, 1, 1}},
    {4, 1, {1, 1, 3, 3}},
    {4, 4, {1, 3, 5, 13}},
    {5, 2, {1, 1, 5, 5, 17}},
    {5, 4, {1, 1, 5, 5, 5}},
    {5, 7, {1, 1, 7, 11, 19}},
}};

constexpr int kBits = 32;

std::array<std::uint32_t, kBits + 1> DirectionNumbers(std::size_t dimension) {
  std::array<std::uint32_t, kBits + 1> v{};
  if (dimension == 0) {
    for (int k = 1; k <= kBits; ++k) v[k] = std::uint32_t{1} << (kBits - k);
    return v;
  }
  const DirectionEntry& e = kDirections[dimension - 1];
  const int s = static_cast<int>(e.s);
  for (int k = 1; k <= kBits; ++k) {
    if (k <= s) {
      v[k] = e.m[k - 1] << (kBits - k);
    } else {
      v[k] = v[k - s] ^ (v[k - s] >> s);
      for (int i = 1; i < s; ++i) {
        if ((e.a >> (s - 1 - i)) & 1u) v[k] ^= v[k - i];
      }
    }
  }
  return v;
}

}  // namespace

std::vector<std::vector<double>> SobolPoints(std::size_t count, std::size_t dimensions) {
  if (dimensions > kSobolMaxDimensions) throw std::invalid_argument("Sobol: too many dimensions");
  std::vector<std::vector<double>> points(count, std::vector<double>(dimensions));
  for (std::size_t d = 0; d < dimensions; ++d) {
    const auto v = DirectionNumbers(d);
    std::uint32_t x = 0;
    for (std::size_t i = 0; i < count; ++i) {
      points[i][d] = static_cast<double>(x) * 0x1.0p-32;
      // Gray-code update: flip the direction number of the lowest zero bit of i.
      int c = 1;
      for (std::size_t value = i; value & 1u; value >>= 1) ++c;
      if (c <= kBits) x ^= v[c];
    }
  }
  return points;
}

}  // namespace storesep::sweep
