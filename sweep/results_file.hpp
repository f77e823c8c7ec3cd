#pragma once
// The HDF5 results file of a study, written once all runs are logged: per-run table, inputs,
// time histories on the common grid, flows and provenance. The layout is the contract of
// results_schema/hdf5_layout.md (checked by tests/sweep/check_results_file.py).
//
// Thread safety: call from one thread; HDF5 is not thread-safe in this build.

#include <hdf5.h>

#include <filesystem>
#include <span>
#include <string>

#include "sweep/completion_log.hpp"
#include "sweep/planner.hpp"
#include "sweep/result_fields.hpp"

namespace storesep::sweep {

inline constexpr const char* kResultsFormat = "storesep-study";
inline constexpr std::int64_t kResultsFormatVersion = 1;

/// What the file says produced it besides this build (sweep/build_info.hpp, recorded always).
struct ResultsFileInfo {
  std::string run_function;  ///< which trajectory produced the results
};

/// Root attributes every study file carries, in the order they are written (provenance first).
std::span<const char* const> StudyRootAttributeNames();

/// Writes one result-field value as a scalar attribute (uint64 as int64: HDF5 attributes of h5py's
/// default integer type).
void WriteFieldAttribute(hid_t object, const std::string& name, const FieldValue& value);

/// Writes the build's provenance (storesep_version, build_type, instruction_set, build_flags) as
/// root attributes of `file`: study and single-run files alike.
void WriteBuildAttributes(hid_t file);

/// Writes `path` (overwriting it) from the plan and every run's record in the completion log.
/// Throws std::runtime_error if a run is missing from the log or HDF5 fails.
void WriteResultsFile(const std::filesystem::path& path, const StudyPlan& plan, const std::filesystem::path& log_path,
                      const LogIndex& index, const ResultsFileInfo& info);

/// Rows per chunk of the (run, time) datasets: 64 runs, widened or narrowed to keep a chunk
/// within 64 KiB-1 MiB where the run count allows.
std::size_t HistoryChunkRows(std::size_t runs, std::size_t time_count);

}  // namespace storesep::sweep
