#include "tools/storesep/rerun_command.hpp"

#include <cstdio>
#include <ostream>

#include <nlohmann/json.hpp>

#include "engine/assembly/store_case_assembly.hpp"
#include "engine/trajectory/simulate.hpp"
#include "sweep/flow_builder.hpp"
#include "sweep/run_outcome.hpp"
#include "sweep/stored_run.hpp"
#include "tools/storesep/exit_codes.hpp"
#include "tools/storesep/sweep_command.hpp"
#include "tools/storesep/trajectory_h5.hpp"
#include "tools/storesep/trajectory_report.hpp"

namespace storesep::cli {
namespace {

constexpr int kExitNotReproduced = 4;

// What the sweep executor does for a run, so the rerun takes the same path through the engine.
trajectory::TrajectoryResult Recompute(const sweep::MaterializedRun& run) {
  if (!run.configuration) return sweep::FailedResult(trajectory::TrajectoryStatus::kInvalidInput, run.error);
  try {
    const auto flow = sweep::BuildAirframeFlow(*run.configuration);
    trajectory::TrajectoryWorkspace workspace;
    return trajectory::SimulateTrajectory(*flow, assembly::MakeStoreCase(*run.configuration), workspace);
  } catch (const std::exception& error) {
    return sweep::FailedResult(trajectory::TrajectoryStatus::kInternalError, error.what());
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
          {"worst_channel", check.worst_channel}};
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
  out << '\n';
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
    stored = sweep::ReadStoredRun(request.results_file, request.run_id);
  } catch (const std::exception& error) {
    err << "storesep rerun: " << error.what() << '\n';
    return kExitInvalidInput;
  }
  if (stored.run_function != CliRunFunctionName()) {
    err << "storesep rerun: " << request.results_file << " was produced by run function \"" << stored.run_function
        << "\", this program runs \"" << CliRunFunctionName() << "\": the reproduction will differ\n";
  }
  const sweep::MaterializedRun run = sweep::MaterializeStoredRun(stored);
  const trajectory::TrajectoryResult result = Recompute(run);
  const sweep::ReproductionCheck check = sweep::CompareWithStored(result, stored);

  if (to_h5 && run.configuration) {
    try {
      WriteTrajectoryH5(result, run.document.dump(2), request.output_file);
    } catch (const std::exception& error) {
      err << "-o " << request.output_file << ": " << error.what() << '\n';
      return kExitInvalidInput;
    }
  } else if (!request.output_file.empty() && !to_h5 && !WriteHistoryCsv(result.history, request.output_file)) {
    err << "-o " << request.output_file << ": cannot write the file\n";
    return kExitInvalidInput;
  }
  if (request.json) {
    nlohmann::json document = TrajectoryJson(result);
    document["run"] = stored.run_id;
    document["inputs"] = InputsJson(stored);
    document["reproduction"] = CheckJson(check, stored);
    out << document.dump(1) << '\n';
  } else {
    out << "run " << stored.run_id << " of " << request.results_file << ", inputs " << InputsJson(stored).dump() << '\n';
    if (!result.history.t_s.empty()) PrintTrajectorySummary(result, out);
    else out << "status: " << trajectory::TrajectoryStatusName(result.status) << " (" << result.message << ")\n";
    PrintCheck(check, stored, out);
  }
  if (result.status == trajectory::TrajectoryStatus::kInternalError && stored.status != "internal_error") return kExitInternalError;
  return check.bit_identical ? kExitOk : kExitNotReproduced;
}

}  // namespace storesep::cli
