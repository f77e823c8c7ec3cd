#pragma once
// One trajectory's time history as an HDF5 file readable by h5py/xarray without custom code:
// /t_s (a dimension scale "time"), one dataset per channel under /history (attached to time, with
// a `units` attribute), every result field of a study's /runs as a root attribute of the same
// name (sweep/result_fields.hpp), the build's provenance, and the configuration text. Written to
// PATH.tmp and renamed when complete. Layout: results_schema/hdf5_layout.md, "Single-run files".

#include <cstdint>
#include <string>

#include "engine/trajectory/trajectory_result.hpp"

namespace storesep::cli {

inline constexpr const char* kTrajectoryFormat = "storesep-trajectory";
inline constexpr std::int64_t kTrajectoryFormatVersion = 1;

/// Throws std::runtime_error naming the HDF5 call that failed.
void WriteTrajectoryH5(const trajectory::TrajectoryResult& result, const std::string& config_text,
                       const std::string& path);

}  // namespace storesep::cli
