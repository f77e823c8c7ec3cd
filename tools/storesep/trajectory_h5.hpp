#pragma once
// One trajectory's time history as an HDF5 file readable by h5py/xarray without custom code:
// /t_s (a dimension scale "time"), one dataset per channel under /history (attached to time, with
// a `units` attribute), the summary as root attributes, and the configuration text. Written to
// PATH.tmp and renamed when complete.

#include <string>

#include "engine/trajectory/trajectory_result.hpp"

namespace storesep::cli {

/// Throws std::runtime_error naming the HDF5 call that failed.
void WriteTrajectoryH5(const trajectory::TrajectoryResult& result, const std::string& config_text,
                       const std::string& path);

}  // namespace storesep::cli
