#pragma once
// Where a trajectory's output samples land on a study's common time grid t_k = k * interval
// (k = 0 .. time_count - 1): the results writer and `storesep rerun` must agree on it exactly.

#include <cstddef>
#include <span>
#include <vector>

namespace storesep::sweep {

struct GridSlots {
  std::vector<std::ptrdiff_t> slot;  ///< grid index of each sample, -1 when off the grid
  std::size_t valid_length = 0;      ///< one past the last grid index filled
};

/// Maps each sample time to the nearest grid index; samples outside [0, time_count) get -1.
GridSlots SlotsOnGrid(std::span<const double> t_s, double output_interval_s, std::size_t time_count);

}  // namespace storesep::sweep
