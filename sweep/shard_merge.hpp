#pragma once
// `storesep merge`: the shard files of one study (sweep --shard K/N) joined into one file whose
// /runs, /inputs, /history and /flows datasets and root attributes are those of a single-machine
// sweep of the same spec: rows in run order, /flows rows in flow order with their run counts
// summed (a flow split over shards keeps the row of its first shard, whose config_json is the
// group's first run in run order, as every shard writes it). What depends on the partition (which
// shard had which runs, how each chose its shard) goes to the group /merge, nowhere else.
// Layout: results_schema/hdf5_layout.md, "Shards and merge".
//
// Thread safety: HDF5 (not thread-safe in this build): one thread at a time.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace storesep::sweep {

/// What one shard file says of itself (root attributes and /shard), read by merge and status.
struct ShardFileFacts {
  std::filesystem::path path;
  std::string spec_hash;
  std::string build;  ///< storesep_version, build_type, instruction_set, build_flags, run_function
  std::int64_t format_version = 0;
  std::int64_t shard = 0;
  std::int64_t shard_count = 0;
  std::string source;
  std::string partition_hash;
  std::int64_t study_run_count = 0;
  std::vector<std::uint64_t> runs;  ///< the `run` scale: study run ids
};

/// Throws std::runtime_error naming the file when it is not a storesep study file or has no /shard.
ShardFileFacts ReadShardFileFacts(const std::filesystem::path& path);

struct MergeOptions {
  bool allow_partial = false;  ///< write the runs present when some are missing
};

struct MergeReport {
  enum class Status { kComplete, kPartial, kRefused };
  Status status = Status::kRefused;
  std::vector<std::string> errors;  ///< why it was refused (or, partial, what is missing), naming runs
  std::vector<std::uint64_t> missing_runs;
  std::vector<std::uint64_t> duplicated_runs;
  std::size_t study_runs = 0;
  std::size_t runs_written = 0;
};

/// Checks that the shards share spec hash, build, format version and partition and together hold
/// every run of the study exactly once, then writes `output` (as OUTPUT.tmp, fsynced and renamed).
/// Refused (nothing written) on a mismatch, a duplicated run, or a missing run without
/// allow_partial; a partial file holds the runs present, its `run` scale their study ids, and /merge
/// says complete = 0 and lists the missing. Throws std::runtime_error when a file cannot be read or
/// written (an existing `output` is never overwritten).
MergeReport MergeShardFiles(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& output,
                            const MergeOptions& options);

}  // namespace storesep::sweep
