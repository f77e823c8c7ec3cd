#include "tools/storesep/merge_command.hpp"

#include <filesystem>
#include <ostream>

#include "sweep/shard_merge.hpp"
#include "sweep/shard_partition.hpp"
#include "tools/storesep/exit_codes.hpp"

namespace storesep::cli {

int RunMerge(const MergeRequest& request, std::ostream& out, std::ostream& err) {
  std::vector<std::filesystem::path> inputs(request.shard_files.begin(), request.shard_files.end());
  sweep::MergeReport report;
  try {
    report = sweep::MergeShardFiles(inputs, request.output, {.allow_partial = request.allow_partial});
  } catch (const std::exception& error) {
    err << "storesep merge: " << error.what() << '\n';
    // A file that is not a shard of a study is bad input; one that cannot be written is not.
    return std::filesystem::exists(request.output) || std::string(error.what()).find("not a") != std::string::npos
               ? kExitInvalidInput
               : kExitInternalError;
  }
  switch (report.status) {
    case sweep::MergeReport::Status::kRefused:
      for (const auto& error : report.errors) err << "storesep merge: " << error << '\n';
      err << "storesep merge: nothing written"
          << (report.duplicated_runs.empty() && !report.missing_runs.empty() ? " (--allow-partial writes the runs present)" : "")
          << '\n';
      return kExitInvalidInput;
    case sweep::MergeReport::Status::kPartial:
      for (const auto& error : report.errors) err << "storesep merge: " << error << '\n';
      out << request.output << ": partial, " << report.runs_written << " of " << report.study_runs << " runs from "
          << inputs.size() << " shard files; missing runs " << sweep::RunRangesText(report.missing_runs) << '\n';
      return kExitIncomplete;
    case sweep::MergeReport::Status::kComplete:
      out << request.output << ": " << report.runs_written << " runs from " << inputs.size() << " shard files\n";
      return kExitOk;
  }
  return kExitInternalError;
}

}  // namespace storesep::cli
