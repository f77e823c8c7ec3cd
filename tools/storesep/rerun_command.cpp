#include "tools/storesep/rerun_command.hpp"

#include <charconv>
#include <cstdio>
#include <optional>
#include <system_error>
#include <memory>
#include <ostream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "engine/assembly/store_case_assembly.hpp"
#include "engine/config/json_text.hpp"
#include "engine/trajectory/simulate.hpp"
#include "sweep/build_info.hpp"
#include "sweep/field_evaluation_policy.hpp"
#include "sweep/flow_builder.hpp"
#include "sweep/result_fields.hpp"
#include "sweep/results_file.hpp"
#include "sweep/run_outcome.hpp"
#include "sweep/stored_run.hpp"
#include "tools/storesep/exit_codes.hpp"
#include "tools/storesep/sweep_command.hpp"
#include "tools/storesep/trajectory_h5.hpp"
#include "tools/storesep/trajectory_report.hpp"

namespace storesep::cli {
namespace {


// What the sweep executor does for a run (sweep/executor.cpp: the group's flow build, then the
// guarded run), so the rerun takes the same path and records a failure with the same message.
// The field is evaluated as the run recorded it (an "auto" flow was resolved by its group's size).
trajectory::TrajectoryResult Recompute(const sweep::MaterializedRun& run, const std::string& recorded_field_evaluation) {
  using trajectory::TrajectoryStatus;
  if (!run.configuration) return sweep::FailedResult(TrajectoryStatus::kInvalidInput, run.error);
  std::shared_ptr<const flow::AirframeFlow> flow;
  config::Configuration resolved = *run.configuration;
  sweep::ApplyRecordedFieldEvaluation(resolved, recorded_field_evaluation);
  try {
    flow = sweep::BuildAirframeFlow(resolved);
  } catch (const std::invalid_argument& error) {
    return sweep::FailedResult(TrajectoryStatus::kInvalidInput, std::string("AirframeFlow: ") + error.what());
  } catch (const std::exception& error) {
    return sweep::FailedResult(TrajectoryStatus::kInternalError, std::string("AirframeFlow: ") + error.what());
  }
  try {
    trajectory::TrajectoryWorkspace workspace;
    return trajectory::SimulateTrajectory(*flow, assembly::MakeStoreCase(*run.configuration), workspace);
  } catch (const std::invalid_argument& error) {
    return sweep::FailedResult(TrajectoryStatus::kInvalidInput, error.what());
  } catch (const std::exception& error) {
    return sweep::FailedResult(TrajectoryStatus::kInternalError, std::string("exception: ") + error.what());
  }
}

// A -march=native build's last bits depend on the instruction set it targeted.
void WarnOnOtherBuild(const sweep::StoredRun& stored, const std::string& file, std::ostream& err) {
  const sweep::BuildInfo& build = sweep::ThisBuild();
  if (stored.instruction_set.empty()) {
    err << "storesep rerun: " << file << " does not record the build that wrote it; a difference in the last bits may "
        << "come from another instruction set or compile flags\n";
    return;
  }
  if (stored.instruction_set != build.instruction_set || stored.build_flags != build.build_flags) {
    err << "storesep rerun: " << file << " was written by a build for " << stored.instruction_set << " with flags \""
        << stored.build_flags << "\"; this one is for " << build.instruction_set << " with flags \"" << build.build_flags
        << "\": results may differ in the last bits\n";
  }
}

nlohmann::json InputsJson(const sweep::StoredRun& stored) {
  nlohmann::json inputs = nlohmann::json::object();
  for (std::size_t i = 0; i < stored.parameters.size(); ++i) inputs[stored.parameters[i].target.name] = stored.inputs[i];
  return inputs;
}

nlohmann::json CheckJson(const sweep::ReproductionCheck& check, const sweep::StoredRun& stored) {
  return {{"bit_identical", check.bit_identical},
          {"status_matches", check.status_matches},
          {"stored_status", stored.status},
          {"compared_values", check.compared_values},
          {"differing_values", check.differing_values},
          {"max_abs_difference", check.max_abs_difference},
          {"worst_channel", check.worst_channel},
          {"differing_fields", check.differing_fields}};
}

void PrintCheck(const sweep::ReproductionCheck& check, const sweep::StoredRun& stored, std::ostream& out) {
  if (check.bit_identical) {
    out << "reproduction: bit-identical (" << check.compared_values << " stored history values, "
        << stored.channels.size() << " channels, status " << stored.status << ")\n";
    return;
  }
  char line[256];
  std::snprintf(line, sizeof line, "reproduction: DIFFERS: %zu of %zu stored history values, max |difference| %.3g in %s",
                check.differing_values, check.compared_values, check.max_abs_difference,
                check.worst_channel.empty() ? "-" : check.worst_channel.c_str());
  out << line;
  if (!check.status_matches) out << "; stored status " << stored.status;
  for (std::size_t i = 0; i < check.differing_fields.size(); ++i) {
    out << (i ? ", " : "; result fields differ: ") << check.differing_fields[i];
  }
  out << '\n';
}

// The run id of `text` if it is a decimal integer naming a run of a file of `run_count` runs.
std::optional<std::uint64_t> RunIdOf(const std::string& text, std::uint64_t run_count) {
  std::int64_t id = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, id);
  if (text.empty() || error != std::errc() || stop != end || id < 0 || static_cast<std::uint64_t>(id) >= run_count) {
    return std::nullopt;
  }
  return static_cast<std::uint64_t>(id);
}

}  // namespace

int RerunStudyRun(const RerunRequest& request, std::ostream& out, std::ostream& err) {
  const bool to_h5 = request.output_file.ends_with(".h5");
  if (!request.output_file.empty() && !to_h5 && !request.output_file.ends_with(".csv")) {
    err << "-o " << request.output_file << ": must end in .h5 or .csv\n";
    return kExitInvalidInput;
  }
  sweep::StoredRun stored;
  try {
    const std::uint64_t run_count = sweep::ReadStoredRunCount(request.results_file);
    const std::optional<std::uint64_t> run_id = RunIdOf(request.run, run_count);
    if (!run_id) {
      err << "storesep rerun: " << request.results_file << ": --run " << config::TruncateText(request.run)
          << ": no such run (" << sweep::ValidRunIds(run_count) << ")\n";
      return kExitInvalidInput;
    }
    stored = sweep::ReadStoredRun(request.results_file, *run_id);
  } catch (const std::exception& error) {
    err << "storesep rerun: " << error.what() << '\n';
    return kExitInvalidInput;
  }
  if (stored.run_function != CliRunFunctionName()) {
    err << "storesep rerun: " << request.results_file << " was produced by run function \"" << stored.run_function
        << "\", this program runs \"" << CliRunFunctionName() << "\": the reproduction will differ\n";
  }
  WarnOnOtherBuild(stored, request.results_file, err);
  const sweep::MaterializedRun run = sweep::MaterializeStoredRun(stored);
  const trajectory::TrajectoryResult result = Recompute(run, sweep::StringField(stored.fields, sweep::field_name::kFieldEvaluation));
  const sweep::ReproductionCheck check = sweep::CompareWithStored(result, stored);

  if (to_h5 && run.configuration) {
    try {
      WriteTrajectoryH5(result, run.document.dump(2), request.output_file);
    } catch (const std::exception& error) {
      err << "-o " << request.output_file << ": " << error.what() << '\n';
      return kExitInvalidInput;
    }
  } else if (!request.output_file.empty() && !to_h5 && !WriteHistoryCsv(result.history, request.output_file, request.units)) {
    err << "-o " << request.output_file << ": cannot write the file\n";
    return kExitInvalidInput;
  }
  if (request.json) {
    nlohmann::json document = TrajectoryJson(result);
    document["run"] = stored.run_id;
    document["inputs"] = InputsJson(stored);
    document["refinement_round"] = stored.refinement_round;
    document["reproduction"] = CheckJson(check, stored);
    out << document.dump(1) << '\n';
  } else {
    out << "run " << stored.run_id << " of " << request.results_file << ", inputs " << InputsJson(stored).dump();
    if (stored.refinement_round > 0) {
      out << ", planned by refinement round " << stored.refinement_round << " (/refinements/"
          << sweep::RefinementRoundGroupName(stored.refinement_round) << ")";
    }
    out << '\n';
    if (!result.history.t_s.empty()) PrintTrajectorySummary(result, request.units, out);
    else out << "status: " << trajectory::TrajectoryStatusName(result.status) << " (" << result.message << ")\n";
    PrintCheck(check, stored, out);
  }
  if (result.status == trajectory::TrajectoryStatus::kInternalError && stored.status != "internal_error") return kExitInternalError;
  return check.bit_identical ? kExitOk : kExitNotReproduced;
}

}  // namespace storesep::cli
