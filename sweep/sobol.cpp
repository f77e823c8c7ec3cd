#include "sweep/sobol.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>

#include <boost/random/sobol.hpp>

namespace storesep::sweep {

static_assert(kSobolMaxDimensions == boost::random::default_sobol_table::max_dimension);

std::vector<std::vector<double>> SobolPoints(std::size_t count, std::size_t dimensions) {
  if (dimensions > kSobolMaxDimensions) {
    throw std::invalid_argument("Sobol: " + std::to_string(dimensions) + " dimensions requested, at most " +
                                std::to_string(kSobolMaxDimensions));
  }
  std::vector<std::vector<double>> points(count, std::vector<double>(dimensions, 0.0));
  if (dimensions == 0) return points;
  // 32-bit integers scaled by 2^-32 exactly, as the stored designs were; point 0 is the origin.
  boost::random::sobol_engine<std::uint32_t, 32> engine(dimensions);
  for (std::size_t i = 1; i < count; ++i) {
    for (double& x : points[i]) x = static_cast<double>(engine()) * 0x1.0p-32;
  }
  return points;
}

}  // namespace storesep::sweep
