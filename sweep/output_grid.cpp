#include "sweep/output_grid.hpp"

#include <algorithm>
#include <cmath>

namespace storesep::sweep {

GridSlots SlotsOnGrid(std::span<const double> t_s, double output_interval_s, std::size_t time_count) {
  GridSlots grid;
  grid.slot.assign(t_s.size(), -1);
  for (std::size_t k = 0; k < t_s.size(); ++k) {
    const double j = std::round(t_s[k] / output_interval_s);
    if (j >= 0 && j < static_cast<double>(time_count)) {
      grid.slot[k] = static_cast<std::ptrdiff_t>(j);
      grid.valid_length = std::max(grid.valid_length, static_cast<std::size_t>(j) + 1);
    }
  }
  return grid;
}

}  // namespace storesep::sweep
