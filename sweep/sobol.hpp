#pragma once
// Sobol low-discrepancy points (unscrambled, Gray-code order, starting at the origin) with the
// Joe-Kuo "new-joe-kuo-6.21201" direction numbers of the first kSobolMaxDimensions dimensions.
//
// Thread safety: stateless free function.

#include <cstddef>
#include <vector>

namespace storesep::sweep {

inline constexpr std::size_t kSobolMaxDimensions = 10;

/// `count` points in [0, 1)^dimensions, point-major. Precondition: dimensions <= kSobolMaxDimensions.
std::vector<std::vector<double>> SobolPoints(std::size_t count, std::size_t dimensions);

}  // namespace storesep::sweep
