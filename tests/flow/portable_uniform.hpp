#pragma once
// Random draws that are the same on every platform (the standard distributions differ between
// standard libraries), for the flow tests' random field points.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

#include "engine/common/vector_types.hpp"

namespace storesep::flow::testing {

class PortableUniform {
 public:
  explicit PortableUniform(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [lo, hi).
  double operator()(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform on the unit sphere (Archimedes: z uniform in [-1, 1], azimuth uniform).
  Vec3 Direction() {
    const double z = (*this)(-1.0, 1.0), phi = (*this)(0.0, 2.0 * std::numbers::pi), r = std::sqrt(1.0 - z * z);
    return {r * std::cos(phi), r * std::sin(phi), z};
  }

 private:
  std::mt19937_64 engine_;
};

}  // namespace storesep::flow::testing
