#include "tools/storesep/status_command.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <optional>
#include <ostream>
#include <set>

#include <nlohmann/json.hpp>

#include "sweep/study_status.hpp"
#include "tools/storesep/exit_codes.hpp"

namespace storesep::cli {
namespace {

std::string SecondsText(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.0f s", seconds);
  return text;
}

}  // namespace

int RunStatus(const StatusRequest& request, std::ostream& out, std::ostream& err) {
  const double now = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  // A shell glob OUT* names a study's log, lock and progress record beside it: one entry per OUT.
  std::vector<sweep::FileStatus> files;
  std::set<std::string> seen;
  for (const auto& argument : request.files) {
    const std::string output = sweep::OutputOfArgument(argument).string();
    if (!seen.insert(output).second) continue;
    try {
      files.push_back(sweep::ReadFileStatus(argument, now));
    } catch (const std::exception& error) {
      err << "storesep status: " << error.what() << '\n';
      return kExitInvalidInput;
    }
  }
  // The shards of one study add up to it; another file stands alone.
  std::uint64_t study_runs = 0, done = 0, failed = 0, missing = 0;
  std::optional<double> seconds_left;
  bool running = false;
  std::int64_t shard_count = 0;
  std::set<std::int64_t> shards_seen;
  std::uint64_t shard_done = 0;
  for (const auto& file : files) {
    done += file.done;
    failed += file.failed;
    running = running || file.state == "in_progress";
    if (file.seconds_left) seconds_left = std::max(seconds_left.value_or(0.0), *file.seconds_left);
    if (file.shard > 0) {
      if (shard_count == 0) {
        shard_count = file.shard_count;
        study_runs += file.study_runs;
      }
      shards_seen.insert(file.shard);
      shard_done += file.done;
    } else {
      study_runs += file.runs;
      missing += file.runs - std::min(file.runs, file.done);
    }
  }
  std::vector<std::int64_t> shards_absent;
  if (shard_count > 0) {
    for (std::int64_t k = 1; k <= shard_count; ++k) {
      if (!shards_seen.count(k)) shards_absent.push_back(k);
    }
  }
  // Shard files' study run count is the whole study's: what no shard has done is missing.
  std::uint64_t shard_study_runs = 0;
  for (const auto& file : files) {
    if (file.shard > 0) {
      shard_study_runs = file.study_runs;
      break;
    }
  }
  if (shard_count > 0) missing += shard_study_runs - std::min(shard_study_runs, shard_done);
  const bool complete = missing == 0 && !running;

  if (request.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& file : files) {
      nlohmann::json row = {{"file", file.output.string()}, {"state", file.state}, {"spec_hash", file.spec_hash},
                            {"shard", file.shard},         {"shard_count", file.shard_count},
                            {"runs", file.runs},           {"study_runs", file.study_runs},
                            {"done", file.done},           {"failed", file.failed},
                            {"missing", file.runs - std::min(file.runs, file.done)}};
      row["seconds_left"] = file.seconds_left ? nlohmann::json(*file.seconds_left) : nlohmann::json(nullptr);
      rows.push_back(row);
    }
    nlohmann::json document = {{"files", rows},         {"study_runs", study_runs}, {"done", done},
                               {"failed", failed},      {"missing", missing},       {"complete", complete},
                               {"shards_absent", shards_absent}};
    document["seconds_left"] = seconds_left ? nlohmann::json(*seconds_left) : nlohmann::json(nullptr);
    out << document.dump(2) << '\n';
    return complete ? kExitOk : kExitIncomplete;
  }
  for (const auto& file : files) {
    out << file.output.string() << ": ";
    if (file.shard > 0) out << "shard " << file.shard << "/" << file.shard_count << ", ";
    out << (file.state == "in_progress" ? "in progress" : file.state == "merged_partial" ? "merged, partial" : "finished")
        << ": " << file.done << " of " << file.runs << " runs done (" << file.failed << " failed), "
        << file.runs - std::min(file.runs, file.done) << " missing";
    if (file.seconds_left) out << ", about " << SecondsText(*file.seconds_left) << " left";
    out << '\n';
  }
  out << "study: " << done << " of " << study_runs << " runs done (" << failed << " failed), " << missing << " missing";
  if (!shards_absent.empty()) {
    out << "; no file of shard";
    for (std::size_t i = 0; i < shards_absent.size(); ++i) out << (i ? ", " : " ") << shards_absent[i];
    out << " of " << shard_count;
  }
  if (seconds_left) out << "; about " << SecondsText(*seconds_left) << " left";
  out << (complete ? "; complete\n" : "; not complete\n");
  return complete ? kExitOk : kExitIncomplete;
}

}  // namespace storesep::cli
