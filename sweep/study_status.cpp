#include "sweep/study_status.hpp"

#include <fstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "engine/config/config_checks.hpp"
#include "engine/trajectory/history_channels.hpp"
#include "sweep/completion_log.hpp"
#include "sweep/hdf5_handles.hpp"
#include "sweep/result_fields.hpp"
#include "sweep/results_file.hpp"
#include "sweep/study_runner.hpp"

namespace storesep::sweep {
namespace {

using h5::Check;
using h5::Handle;

bool EndsWith(const std::string& text, const std::string& suffix) {
  return text.size() >= suffix.size() && text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::optional<ProgressRecord> ReadProgressRecord(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) return std::nullopt;
  try {
    const nlohmann::json j = nlohmann::json::parse(in);
    ProgressRecord record;
    record.spec_hash = j.at("spec_hash").get<std::string>();
    record.runs = j.at("runs").get<std::uint64_t>();
    record.study_runs = j.at("study_runs").get<std::uint64_t>();
    record.shard = j.at("shard").get<std::int64_t>();
    record.shard_count = j.at("shard_count").get<std::int64_t>();
    record.time_count = j.at("time_count").get<std::size_t>();
    record.channels = j.at("channels").get<std::vector<std::string>>();
    record.started_unix_s = j.at("started_unix_s").get<double>();
    record.resumed = j.at("resumed").get<std::uint64_t>();
    return record;
  } catch (const nlohmann::json::exception& error) {
    throw std::runtime_error(path.string() + ": not a storesep progress record (" + error.what() + ")");
  }
}

FileStatus FinishedStatus(const std::filesystem::path& output) {
  const h5::QuietErrorStack quiet;
  Handle file(H5Fopen(output.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose, "open " + output.string());
  if (H5Aexists(file, "format") <= 0 || h5::ReadStringAttribute(file, "format") != kResultsFormat) {
    throw std::runtime_error(output.string() + ": not a storesep study results file");
  }
  FileStatus status;
  status.output = output;
  status.state = "finished";
  status.spec_hash = h5::ReadStringAttribute(file, "spec_hash");
  status.runs = static_cast<std::uint64_t>(h5::ReadIntAttribute(file, "run_count"));
  status.study_runs = status.runs;
  status.done = status.runs;
  if (H5Lexists(file, kShardGroup, H5P_DEFAULT) > 0) {
    Handle shard(H5Gopen2(file, kShardGroup, H5P_DEFAULT), H5Gclose, "open /shard");
    status.shard = h5::ReadIntAttribute(shard, "shard");
    status.shard_count = h5::ReadIntAttribute(shard, "shard_count");
    status.study_runs = static_cast<std::uint64_t>(h5::ReadIntAttribute(shard, "study_run_count"));
  }
  if (H5Lexists(file, "merge", H5P_DEFAULT) > 0) {
    Handle merge(H5Gopen2(file, "merge", H5P_DEFAULT), H5Gclose, "open /merge");
    status.study_runs = static_cast<std::uint64_t>(h5::ReadIntAttribute(merge, "study_run_count"));
    if (h5::ReadIntAttribute(merge, "complete") == 0) {
      status.state = "merged_partial";
      status.runs = status.study_runs;  // the file stands for the whole study: what is not in it is missing
    }
  }
  // Failed runs: their status (sweep::IsFailure, the same rule as RowIsFailure).
  const std::string path = std::string("runs/") + field_name::kStatus;
  Handle dataset(H5Dopen2(file, path.c_str(), H5P_DEFAULT), H5Dclose, "open /" + path);
  Handle type = h5::StringType();
  Handle space(H5Dget_space(dataset), H5Sclose, "get a space");
  const auto n = static_cast<std::size_t>(H5Sget_simple_extent_npoints(space));
  std::vector<char*> raw(n, nullptr);
  if (n) Check(H5Dread(dataset, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, raw.data()), "read /" + path);
  const std::size_t status_field = ResultFieldIndex(field_name::kStatus);
  ResultRow row(TrajectoryResultFields().size());
  for (std::size_t i = 0; i < n; ++i) {
    row[status_field] = std::string(raw[i] ? raw[i] : "");
    if (RowIsFailure(row)) ++status.failed;
  }
  if (n) H5Dvlen_reclaim(type, space, H5P_DEFAULT, raw.data());
  return status;
}

FileStatus InProgressStatus(const std::filesystem::path& output, double now_unix_s) {
  const auto log_path = LogPathOf(output);
  const std::optional<ProgressRecord> progress = ReadProgressRecord(ProgressPathOf(output));
  // Without its record (a log left by an older build) a record may be as large as any study's.
  std::vector<std::string> all_channels;
  for (const auto& channel : trajectory::HistoryChannelDefinitions()) all_channels.push_back(channel.name);
  const RecordBounds bounds = progress ? RecordBoundsOf(progress->time_count, progress->channels)
                                       : RecordBoundsOf(config::kMaxOutputSamples, all_channels);
  const auto index = IndexCompletionLog(log_path, bounds);
  if (!index) throw std::runtime_error(output.string() + ": neither a results file nor a completion log");
  FileStatus status;
  status.output = output;
  status.state = "in_progress";
  status.runs = progress ? progress->runs : index->run_count;
  status.study_runs = progress ? progress->study_runs : index->run_count;
  status.shard = progress ? progress->shard : 0;
  status.shard_count = progress ? progress->shard_count : 0;
  status.spec_hash = progress ? progress->spec_hash : "";
  status.done = index->logged;
  std::ifstream in(log_path, std::ios::binary);
  for (const std::int64_t offset : index->offset_of_run) {
    if (offset >= 0 && RowIsFailure(ReadLoggedRun(in, *index, offset, log_path.string()).fields)) ++status.failed;
  }
  if (progress && status.done > progress->resumed && now_unix_s > progress->started_unix_s) {
    const double rate = static_cast<double>(status.done - progress->resumed) / (now_unix_s - progress->started_unix_s);
    status.seconds_left = static_cast<double>(status.runs - std::min(status.runs, status.done)) / rate;
  }
  return status;
}

}  // namespace

std::filesystem::path ProgressPathOf(const std::filesystem::path& output) { return output.string() + ".progress.json"; }

bool WriteProgressRecord(const std::filesystem::path& path, const ProgressRecord& record) {
  const nlohmann::json j = {{"format", "storesep-progress"}, {"spec_hash", record.spec_hash}, {"runs", record.runs},
                            {"study_runs", record.study_runs}, {"shard", record.shard}, {"shard_count", record.shard_count},
                            {"time_count", record.time_count}, {"channels", record.channels},
                            {"started_unix_s", record.started_unix_s}, {"resumed", record.resumed}};
  std::ofstream out(path, std::ios::trunc);
  out << j.dump() << '\n';
  out.close();
  return !out.fail();
}

std::filesystem::path OutputOfArgument(const std::filesystem::path& argument) {
  std::string text = argument.string();
  for (const char* suffix : {".progress.json", ".log", ".tmp", ".lock"}) {
    if (EndsWith(text, suffix)) return text.substr(0, text.size() - std::string(suffix).size());
  }
  return argument;
}

FileStatus ReadFileStatus(const std::filesystem::path& argument, double now_unix_s) {
  const std::filesystem::path output = OutputOfArgument(argument);
  // A log beside a results file is a refinement's or a rewrite's: the log is what is running.
  if (std::filesystem::exists(LogPathOf(output))) return InProgressStatus(output, now_unix_s);
  if (std::filesystem::is_regular_file(output)) return FinishedStatus(output);
  throw std::runtime_error(argument.string() + ": no results file " + output.string() + " and no completion log " +
                           LogPathOf(output).string());
}

}  // namespace storesep::sweep
