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
#include <vector>

#include "sweep/completion_log.hpp"
#include "sweep/hdf5_handles.hpp"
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

/// The group a shard's file has and a single machine's has not (results_schema/hdf5_layout.md,
/// "Shards"): which shard of which partition, and how it was chosen.
inline constexpr const char* kShardGroup = "shard";

struct ShardRecord {
  std::int64_t shard = 1;        ///< K of K/N, from 1
  std::int64_t shard_count = 1;  ///< N
  std::string source;            ///< what chose the shard: "--shard 2/4", "SLURM_ARRAY_TASK_ID=5 (...)", ...
  std::uint64_t partition_hash = 0;  ///< sweep/shard_partition.hpp
  std::string partition_rule;
  std::vector<std::uint64_t> runs;  ///< the shard's study run ids, ascending
};

/// Writes `path` (overwriting it) as WriteResultsFile does, with only the shard's runs: its rows of
/// /runs, /inputs and /history in run order, the `run` scale holding their study run ids; /flows
/// the flows of its runs, the `flow` scale holding their study flow indices (which /runs/flow_index
/// holds too), run_count their runs in this shard; the root run_count the shard's runs; and the
/// group /shard. Throws as WriteResultsFile.
void WriteShardResultsFile(const std::filesystem::path& path, const StudyPlan& plan, const std::filesystem::path& log_path,
                           const LogIndex& index, const ResultsFileInfo& info, const ShardRecord& shard);

/// What a refinement round (`storesep refine`) records of itself in /refinements/round_N besides
/// its plan's spec, hash and run range (results_schema/hdf5_layout.md, "/refinements").
struct RefinementRound {
  std::int64_t round = 1;  ///< 1 for the study's first round
  std::string axis;        ///< the /inputs column refined
  std::string unit;        ///< its unit (the study file's unit system)
  double tolerance = 0.0;  ///< in `unit`
  std::string tolerance_rule;  ///< how the tolerance was chosen ("--tolerance", or the default's rule)
  double max_risk = 0.0;       ///< of the cell verdicts that chose the intervals
  std::string max_runs_rule;   ///< what --max-runs did ("none", "trimmed ...")
  std::string boundary_before_json;  ///< the boundary intervals the round started from
};

/// "round_N".
std::string RefinementRoundGroupName(std::int64_t round);

/// Writes `path` (overwriting it) as the finished study `existing` continued by a refinement
/// round: every dataset of /runs, /inputs, /history grows by the round's runs (the study's runs
/// first, unchanged), /flows by the round's new flows (a flow with the cache key of one the study
/// has keeps its row and counts the round's runs), the root attributes are the study's (run_count
/// updated), /refinements gains the round's record. An /envelope group is not carried over: it
/// describes the runs before the round. Throws std::runtime_error if the round does not continue
/// the file (its first run id is not the file's run count, its grid does not fit), a run is
/// missing from the log or HDF5 fails.
void AppendResultsFile(const std::filesystem::path& path, const std::filesystem::path& existing,
                       const StudyPlan& round_plan, const std::filesystem::path& log_path, const LogIndex& index,
                       const RefinementRound& round);

/// Adds the attribute boundary_after_json to /refinements/round_N of `path` (the round's file
/// before its rename: the boundary after the round is computed from the file itself).
void WriteRefinementOutcome(const std::filesystem::path& path, std::int64_t round, const std::string& boundary_after_json);

/// Creates a 1-D (run or flow) or 2-D (run, time) dataset as the study writer does: its chunks, shuffle +
/// gzip for numbers (not strings), NaN fill for floats and the `units` attribute (`storesep merge`).
h5::Handle CreateResultsDataset(hid_t parent, const std::string& name, hid_t file_type, const std::vector<hsize_t>& dims,
                                const std::string& units);

/// Rows per chunk of the (run, time) datasets: 64 runs, widened or narrowed to keep a chunk
/// within 64 KiB-1 MiB where the run count allows.
std::size_t HistoryChunkRows(std::size_t runs, std::size_t time_count);

}  // namespace storesep::sweep
