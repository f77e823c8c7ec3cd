#include "tools/storesep/run_command.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <optional>
#include <ostream>

#include <nlohmann/json.hpp>

#include "engine/assembly/airframe_flow_options.hpp"
#include "engine/assembly/store_case_assembly.hpp"
#include "engine/common/input_error.hpp"
#include "engine/common/units.hpp"
#include "engine/config/config_reader.hpp"
#include "engine/flow/peak_local_mach.hpp"
#include "sweep/field_evaluation_policy.hpp"
#include "tools/storesep/critical_mach_report.hpp"
#include "tools/storesep/exit_codes.hpp"
#include "engine/trajectory/simulate.hpp"
#include "tools/storesep/trajectory_h5.hpp"
#include "tools/storesep/trajectory_report.hpp"

namespace storesep::cli {
namespace {

struct StageTimes {
  double flow_build_s = 0.0;
  double field_table_build_s = 0.0;  // 0 for a direct field
  double clearance_build_s = 0.0;
  double trajectory_s = 0.0;
};

template <typename Stage>
double WallSeconds(Stage&& stage) {
  const auto start = std::chrono::steady_clock::now();
  stage();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int RunTrajectory(const RunRequest& request, std::ostream& out, std::ostream& err) {
  const auto loaded = LoadConfigurationOrReport(request.config_file, err);
  if (!loaded) return kExitInvalidInput;
  config::Configuration config = *loaded;
  if (request.field_evaluation == "direct") config.trajectory.field_evaluation = config::FieldEvaluationMode::kDirect;
  if (request.field_evaluation == "tabulated") config.trajectory.field_evaluation = config::FieldEvaluationMode::kTabulated;
  if (request.field_evaluation == "auto") config.trajectory.field_evaluation = config::FieldEvaluationMode::kAuto;
  sweep::ResolveFieldEvaluation(config, 1);  // one run: a table would not pay for itself
  if (!config.release) {
    err << request.config_file << ": /release: a trajectory needs a released store\n";
    return kExitInvalidInput;
  }
  const bool to_h5 = request.output_file.ends_with(".h5");
  if (!request.output_file.empty() && !to_h5 && !request.output_file.ends_with(".csv")) {
    err << "-o " << request.output_file << ": must end in .h5 or .csv\n";
    return kExitInvalidInput;
  }
  // A document that passed the reader may still describe something the model cannot build (an
  // InputError: exit 2 with its pointer); any other exception is an internal error (main.cpp).
  // Each build is timed on its own (wall seconds, "timing_s" of --json), so a user can see what a
  // study will cost per run and per flow.
  std::optional<flow::AirframeFlow> built;
  std::optional<trajectory::StoreCase> built_case;
  StageTimes times;
  try {
    flow::AirframeFlowOptions options = assembly::AirframeFlowOptionsFor(config);
    const flow::FieldEvaluation evaluation = options.field_evaluation;
    options.field_evaluation = flow::FieldEvaluation::kDirect;
    times.flow_build_s = WallSeconds([&] { built.emplace(flow::AirframeFlow::Build(config.airframe, options)); });
    if (evaluation == flow::FieldEvaluation::kTabulated) {
      times.field_table_build_s = WallSeconds(
          [&] { built.emplace(flow::AirframeFlow::WithFieldTable(std::move(*built), config.airframe, options.field_table)); });
    }
    std::shared_ptr<const clearance::AirframeClearanceModel> clearance_model;
    times.clearance_build_s = WallSeconds([&] { clearance_model = assembly::MakeClearanceModel(config); });
    built_case.emplace(assembly::MakeStoreCase(config, std::move(clearance_model)));
  } catch (const InputError& error) {
    err << request.config_file << ": " << error.Located() << '\n';
    return kExitInvalidInput;
  }
  const flow::AirframeFlow& airframe = *built;
  for (const auto& fit : airframe.BodyFits()) {
    if (!fit.report.acceptable) err << "warning: source fit of " << fit.body << ": " << fit.report.warning << '\n';
  }
  // The method's own limit, judged before any time is spent on the trajectory.
  const flow::PeakLocalMach peak = flow::CalcPeakLocalMach(config.airframe, airframe);
  if (!AcceptCriticalMach(config, request.config_file, peak, err)) return kExitInvalidInput;
  const trajectory::StoreCase& store_case = *built_case;
  trajectory::TrajectoryWorkspace workspace;
  trajectory::TrajectoryResult result;
  times.trajectory_s = WallSeconds([&] { result = trajectory::SimulateTrajectory(airframe, store_case, workspace); });

  if (to_h5) {
    std::ifstream config_in(request.config_file);
    const std::string config_text((std::istreambuf_iterator<char>(config_in)), std::istreambuf_iterator<char>());
    try {
      WriteTrajectoryH5(result, config_text, request.output_file);
    } catch (const std::exception& error) {
      err << "-o " << request.output_file << ": " << error.what() << '\n';
      return kExitInvalidInput;
    }
  } else if (!request.output_file.empty() && !WriteHistoryCsv(result.history, request.output_file, request.units)) {
    err << "-o " << request.output_file << ": cannot write the file\n";
    return kExitInvalidInput;
  }
  if (request.json) {
    nlohmann::json document = TrajectoryJson(result);
    AddPeakLocalMachJson(peak, document);
    // Wall seconds; "trajectory" is the integration with its clearance tracking.
    document["timing_s"] = {{"flow_build", times.flow_build_s},
                            {"field_table_build", times.field_table_build_s},
                            {"clearance_build", times.clearance_build_s},
                            {"trajectory", times.trajectory_s}};
    out << document.dump(1) << '\n';
  } else {
    PrintTrajectorySummary(result, request.units, out);
    PrintPeakLocalMach(peak, out);
  }
  // Exactly as a sweep judges its runs: a trajectory that did not finish has no answer.
  return trajectory::IsFinished(result.status) ? kExitOk : kExitRunsFailed;
}

}  // namespace storesep::cli
