#pragma once
// Sobol low-discrepancy points: boost::random::sobol_engine (Joe-Kuo "new-joe-kuo-6.21201"
// direction numbers, unscrambled, Gray-code order), preceded by the origin, the sequence's first
// point, which Boost skips. These are the points the hand-written generator this replaced gave in
// its 10 dimensions, bit for bit, so designs stored before the change are reproduced.
//
// Thread safety: stateless free function.

#include <cstddef>
#include <vector>

namespace storesep::sweep {

/// The dimensions Boost's direction-number table covers (checked against it in sobol.cpp).
inline constexpr std::size_t kSobolMaxDimensions = 3667;

/// `count` points in [0, 1)^dimensions, point-major, each coordinate a multiple of 2^-32.
/// Throws std::invalid_argument if dimensions > kSobolMaxDimensions.
std::vector<std::vector<double>> SobolPoints(std::size_t count, std::size_t dimensions);

}  // namespace storesep::sweep
