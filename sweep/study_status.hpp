#pragma once
// How far a study is (`storesep status`): per results file, shard file or study in progress
// (OUT.log, with the progress record OUT.progress.json that RunStudy keeps beside it), the runs
// done, failed and missing and, while it runs, the time left at its rate so far.
//
// Thread safety: HDF5 (not thread-safe in this build): one thread at a time.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace storesep::sweep {

/// OUT.progress.json: what a running study's log does not say (its shard's run count, the grid and
/// channels that bound its records, when this attempt started and how many runs it resumed).
std::filesystem::path ProgressPathOf(const std::filesystem::path& output);

struct ProgressRecord {
  std::string spec_hash;
  std::uint64_t runs = 0;        ///< of the study, or of the shard
  std::uint64_t study_runs = 0;
  std::int64_t shard = 0;        ///< 0: not a shard
  std::int64_t shard_count = 0;
  std::size_t time_count = 0;
  std::vector<std::string> channels;
  double started_unix_s = 0.0;
  std::uint64_t resumed = 0;
};

/// Writes the record (replacing one left by an earlier attempt); false when it cannot be written
/// (a full disk: the study goes on, and `status` reads the log alone).
bool WriteProgressRecord(const std::filesystem::path& path, const ProgressRecord& record);

struct FileStatus {
  std::filesystem::path output;  ///< OUT (the results file, written or to be written)
  std::string state;             ///< "finished", "in_progress", "merged_partial"
  std::string spec_hash;
  std::int64_t shard = 0;        ///< 0: not a shard
  std::int64_t shard_count = 0;
  std::uint64_t runs = 0;        ///< the file's (or shard's) runs
  std::uint64_t study_runs = 0;
  std::uint64_t done = 0;        ///< failed ones included
  std::uint64_t failed = 0;
  std::optional<double> seconds_left;  ///< in progress, at the rate of this attempt
};

/// `argument`: OUT, OUT.log, OUT.tmp, OUT.lock or OUT.progress.json. Throws std::runtime_error when
/// there is neither a results file nor a log, or one cannot be read.
FileStatus ReadFileStatus(const std::filesystem::path& argument, double now_unix_s);

/// OUT of an argument (the suffixes above stripped).
std::filesystem::path OutputOfArgument(const std::filesystem::path& argument);

}  // namespace storesep::sweep
