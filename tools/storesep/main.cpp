// The storesep command line: one program, one subcommand per job.

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <unistd.h>

#include <CLI/CLI.hpp>

#include "engine/common/input_error.hpp"
#include "engine/flow/dense_lu.hpp"
#include "sweep/build_info.hpp"
#include "sweep/hdf5_handles.hpp"
#include "tools/storesep/envelope_command.hpp"
#include "tools/storesep/refine_command.hpp"
#include "tools/storesep/exit_codes.hpp"
#include "tools/storesep/merge_command.hpp"
#include "tools/storesep/plan_command.hpp"
#include "tools/storesep/report_command.hpp"
#include "tools/storesep/schema_command.hpp"
#include "tools/storesep/status_command.hpp"
#include "tools/storesep/rerun_command.hpp"
#include "tools/storesep/run_command.hpp"
#include "tools/storesep/survey_flow_command.hpp"
#include "tools/storesep/survey_loads_command.hpp"
#include "tools/storesep/survey_wing_command.hpp"
#include "tools/storesep/sweep_command.hpp"
#include "tools/storesep/validate_command.hpp"

namespace {

// `-o ""` names no file: refused before anything is computed (issue 14: a sweep ran the whole study
// and then failed at the rename; run and rerun took it for "no file" and wrote nothing).
bool RefuseEmptyOutput(const CLI::App* command, const CLI::Option* output, const std::string& value) {
  if (!*command || output->count() == 0 || !value.empty()) return false;
  std::cerr << "storesep " << command->get_name() << ": -o/--output is empty: name the output file\n";
  return true;
}

}  // namespace

int main(int argc, char** argv) {
  storesep::sweep::h5::SkipLibraryShutdownAtExit();
  CLI::App app{"storesep: six-degree-of-freedom store separation trajectories up to the critical Mach number"};
  const storesep::sweep::BuildInfo& build = storesep::sweep::ThisBuild();
  app.set_version_flag("--version", "storesep " + build.software_version + " (" + build.build_type + ", " +
                                        build.instruction_set + "; lattice LU " + storesep::flow::DenseLuBackend() + ")");
  app.require_subcommand(1);

  std::vector<std::string> validate_files;
  CLI::App* validate = app.add_subcommand("validate", "Check configuration files and study specs; print a summary or every error");
  validate->add_option("files", validate_files, "Configuration JSON files")->required();

  CLI::App* survey = app.add_subcommand("survey", "Evaluate the flow field or loads without a trajectory");
  survey->require_subcommand(1);
  storesep::cli::SurveyFlowRequest flow_request;
  CLI::App* survey_flow = survey->add_subcommand("flow", "Perturbation velocity of the airframe at surveyed points");
  survey_flow->add_option("config", flow_request.config_file, "Configuration JSON file")->required();
  survey_flow->add_option("--mach", flow_request.mach, "Mach number (default: the config's)");
  survey_flow->add_option("--alpha-deg", flow_request.alpha_deg, "Aircraft angle of attack, degrees (default: the config's)");
  survey_flow->add_option("--sideslip-deg", flow_request.sideslip_deg,
                          "Aircraft sideslip, degrees, > 0 wind from the right (default: the config's)");
  survey_flow->add_option("--points", flow_request.points_file,
                          "CSV of field points with header xi_m,eta_m,zeta_m or xi_ft,eta_ft,zeta_ft")->required();
  survey_flow->add_option("--components", flow_request.components, "Only these components (comma-separated; default: all)")
      ->delimiter(',');
  survey_flow->add_flag("--json", flow_request.json, "Print one JSON object");
  storesep::cli::SurveyWingRequest wing_request;
  CLI::App* survey_wing = survey->add_subcommand("wing", "Lift and load distributions of the wing-pylon vortex lattice");
  survey_wing->add_option("config", wing_request.config_file, "Configuration JSON file")->required();
  survey_wing->add_option("--mach", wing_request.mach, "Mach number (default: the config's)");
  survey_wing->add_option("--alpha-deg", wing_request.alpha_deg, "Aircraft angle of attack, degrees (default: the config's)");
  survey_wing->add_option("--sideslip-deg", wing_request.sideslip_deg,
                          "Aircraft sideslip, degrees, > 0 wind from the right (default: the config's)");
  survey_wing->add_flag("--json", wing_request.json, "Print one JSON object");

  storesep::cli::SurveyLoadsRequest loads_request;
  CLI::App* survey_loads = survey->add_subcommand("loads", "Loads on the released store at carriage or displaced (report figs 16, 17)");
  survey_loads->add_option("config", loads_request.config_file, "Configuration JSON file")->required();
  survey_loads->add_option("--mach", loads_request.mach, "Mach number (default: the config's)");
  survey_loads->add_option("--alpha-deg", loads_request.alpha_deg,
                           "Angle of attack, degrees, or a grid from:step:to (default: the config's)");
  survey_loads->add_option("--dz-over-d", loads_request.dz_over_d, "Drop below carriage in store diameters, or a grid from:step:to")
      ->capture_default_str();
  survey_loads->add_option("--attitude-deg", loads_request.attitude_deg,
                           "Attitude change psi,theta,phi from carriage, degrees (default: 0,0,0, the carriage attitude)")
      ->delimiter(',');
  survey_loads->add_flag("--json", loads_request.json, "Print one JSON object");

  storesep::cli::RunRequest run_request;
  CLI::App* run = app.add_subcommand("run", "One trajectory of the configuration's released store");
  run->add_option("config", run_request.config_file, "Configuration JSON file")->required();
  CLI::Option* run_output = run->add_option("-o,--output", run_request.output_file, "Write the time history (.h5 or .csv; default: no file)");
  run->add_flag("--json", run_request.json, "Print the summary and history as one JSON object");
  run->add_option("--field-evaluation", run_request.field_evaluation,
                  "Override /trajectory/field_evaluation: direct (the reference), tabulated, or auto (direct for one run); "
                  "default: the configuration's")
      ->check(CLI::IsMember({"direct", "tabulated", "auto"}));
  std::string run_units = "SI";
  run->add_option("--units", run_units, "Units of the text summary and a CSV history: SI or US (ft, ft/s, lbf/ft^2); JSON and .h5 stay SI")
      ->check(CLI::IsMember({"SI", "US"}))
      ->capture_default_str();

  storesep::cli::PlanRequest plan_request;
  bool plan_no_estimate = false;
  CLI::App* plan = app.add_subcommand("plan", "Expand a study spec into its run table and estimate its duration");
  plan->add_option("spec", plan_request.spec_file, "Study spec JSON file")->required();
  plan->add_flag("--json", plan_request.json, "Print the plan as one JSON object");
  plan->add_option("--threads", plan_request.threads, "Worker threads the estimate assumes; 0: all cores")->capture_default_str();
  plan->add_flag("--no-estimate", plan_no_estimate, "Skip the calibration runs behind the duration estimate");
  plan->add_option("--shards", plan_request.shards, "Print the partition over N shards (sweep --shard K/N) and each shard's estimate; default: none")
      ->check(CLI::PositiveNumber);

  storesep::cli::SweepRequest sweep_request;
  CLI::App* sweep = app.add_subcommand("sweep", "Run a study (or resume an interrupted one) into an HDF5 file");
  sweep->add_option("spec", sweep_request.spec_file, "Study spec JSON file")->required();
  CLI::Option* sweep_output = sweep->add_option("-o,--output", sweep_request.output, "Results file (.h5)")->required();
  sweep->add_option("--threads", sweep_request.threads,
                    "Worker threads; 0: the CPUs granted (SLURM_CPUS_PER_TASK, else the affinity mask)")
      ->capture_default_str();
  sweep->add_option("--shard", sweep_request.shard,
                    "Run shard K of N (K from 1) into OUT.shard-K-of-N.h5; default: from a Slurm job array or an MPI "
                    "launcher's rank and size, if any");

  storesep::cli::MergeRequest merge_request;
  CLI::App* merge = app.add_subcommand("merge", "Join the shard files of one study (sweep --shard) into the file one machine writes");
  merge->add_option("shards", merge_request.shard_files, "Shard files OUT.shard-K-of-N.h5")->required();
  CLI::Option* merge_output = merge->add_option("-o,--output", merge_request.output, "Merged results file (.h5)")->required();
  merge->add_flag("--allow-partial", merge_request.allow_partial,
                  "Write the runs present when some are missing, list the missing ones and exit 3");

  storesep::cli::StatusRequest status_request;
  CLI::App* status_command = app.add_subcommand(
      "status", "Runs done, failed and missing of results files, shard files or studies in progress (OUT.log), and time left");
  status_command->add_option("files", status_request.files, "OUT.h5 files (or their .log, .tmp, .lock, .progress.json)")->required();
  status_command->add_flag("--json", status_request.json, "Print one JSON object");

  storesep::cli::RerunRequest rerun_request;
  CLI::App* rerun = app.add_subcommand("rerun", "Reproduce one run of a finished study from its results file");
  rerun->add_option("results", rerun_request.results_file, "Study results file (.h5) written by storesep sweep")->required();
  rerun->add_option("--run", rerun_request.run, "Run id (row of /runs)")->required();
  CLI::Option* rerun_output = rerun->add_option("-o,--output", rerun_request.output_file, "Write the full time history (.h5 or .csv; default: no file)");
  rerun->add_flag("--json", rerun_request.json, "Print the summary, history and reproduction check as one JSON object");
  std::string rerun_units = "SI";
  rerun->add_option("--units", rerun_units, "Units of the text summary and a CSV history: SI or US; JSON and .h5 stay SI")
      ->check(CLI::IsMember({"SI", "US"}))
      ->capture_default_str();

  storesep::cli::RefineRequest refine_request;
  CLI::App* refine = app.add_subcommand(
      "refine",
      "Adaptive boundary refinement of a finished grid or zip study: bisects between neighbouring cells along AXIS "
      "whose verdicts differ, runs the new sweep points (same Monte Carlo samples and seeds) and appends them to the "
      "file; repeat until nothing is left to refine");
  refine->add_option("results", refine_request.results_file, "Study results file (.h5) written by storesep sweep")
      ->required();
  refine->add_option("--axis", refine_request.axis, "Sweep axis to refine (an /inputs column, e.g. alpha_deg)")->required();
  refine->add_option("--tolerance", refine_request.tolerance,
                     "Bisect only gaps wider than this, in the axis' unit (the file's unit system); default: 1/8 of the "
                     "smallest spacing of the axis' values in the study's spec");
  refine->add_option("--max-runs", refine_request.max_runs,
                     "At most this many new runs: the widest intervals are kept first (whole sweep points); default: no cap");
  refine->add_option("--max-risk", refine_request.max_risk, "Cell verdicts as storesep envelope --max-risk")
      ->capture_default_str();
  refine->add_option("--safe-end", refine_request.safe_end,
                     "How the boundary interval is read, as storesep envelope --safe-end: low, high or auto")
      ->capture_default_str();
  refine->add_option("--threads", refine_request.threads, "Worker threads; 0: all cores")->capture_default_str();
  refine->add_flag("--json", refine_request.json, "Print the round (new points, intervals before and after) as JSON");

  storesep::cli::EnvelopeCommandRequest envelope_request;
  CLI::App* envelope = app.add_subcommand(
      "envelope",
      "Safe-separation envelope of a finished study: cells over input axes, unsafe-fraction interval, miss "
      "distances, verdicts; without --json and -o it also writes the /envelope group into the results file");
  envelope->add_option("results", envelope_request.results_file, "Study results file (.h5) written by storesep sweep")
      ->required();
  envelope->add_option("--by", envelope_request.by,
                       "Input columns (of /inputs) that form the cells, comma-separated (default: the study's sweep axes)")
      ->delimiter(',');
  envelope->add_option("--max-risk", envelope_request.max_risk,
                       "Acceptable probability of an unsafe release: a Monte Carlo cell is safe when the upper "
                       "confidence bound of its unsafe fraction is below it")
      ->capture_default_str();
  envelope->add_option("--confidence", envelope_request.confidence,
                       "Two-sided confidence of the Clopper-Pearson interval of the unsafe fraction")
      ->capture_default_str();
  envelope->add_option("--bins", envelope_request.bins,
                       "Equal-width bins of a continuous column with more than 12 distinct values (Monte Carlo "
                       "inputs, Latin hypercube and Sobol axes); grid and zip sweep values are used as they are")
      ->capture_default_str();
  envelope->add_flag("--json", envelope_request.json,
                     "Print one JSON object (cells, \"boundary\" rows with --boundary, \"sensitivity\" ranking and "
                     "\"sobol\" indices of a Monte Carlo study)");
  envelope->add_option("--boundary", envelope_request.boundary_axis,
                       "Boundary along this axis (one of --by): per value of the other axes, the largest safe value "
                       "by interpolation of the cells' margin, with the interval it lies in (default: no boundary)");
  envelope->add_option("--safe-end", envelope_request.safe_end,
                       "End of the --boundary axis that is safe: low (walk ascending), high (descending, e.g. "
                       "ejection velocity) or auto (the end the margin rises toward)")
      ->capture_default_str();
  envelope->add_option("-o,--output", envelope_request.output_file, "Write the envelope as .json or .csv (default: no file)");
  envelope->add_flag("--store", envelope_request.store, "Write the /envelope group into the results file also with --json or -o");

  storesep::cli::ReportRequest report_request;
  CLI::App* report = app.add_subcommand(
      "report", "One self-contained HTML review page of a finished study: inputs, criteria, envelope table and map, "
                "boundary, sensitivity, the five worst runs with trajectory plots, failed runs");
  report->add_option("results", report_request.results_file, "Study results file (.h5) written by storesep sweep")
      ->required();
  report->add_option("-o,--output", report_request.output_file, "The HTML page to write")->required();
  report->add_option("--python", report_request.python,
                     "Python interpreter of the page generator (default: " + storesep::cli::ConfiguredPython() +
                         ", chosen when storesep was configured)");

  storesep::cli::SchemaRequest schema_request;
  CLI::App* schema = app.add_subcommand("schema", "Print the result-field, history-channel or exit-code table");
  schema->add_option("table", schema_request.table, "results or exit-codes")
      ->required()
      ->check(CLI::IsMember({"results", "exit-codes"}));
  schema->add_flag("--json", schema_request.json, "One JSON document (the default is indented JSON)");
  schema->add_flag("--markdown", schema_request.markdown, "Markdown tables, as in the layout document and README");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    // CLI11 prints help, the version or the usage error; its own statuses (104-114 for usage errors)
    // are not storesep's, so a rejected command line is invalid input like any other (exit_codes.cpp).
    const int status = app.exit(error);
    return status == static_cast<int>(CLI::ExitCodes::Success) ? storesep::cli::kExitOk
                                                                : storesep::cli::kExitInvalidInput;
  }
  if (RefuseEmptyOutput(run, run_output, run_request.output_file) ||
      RefuseEmptyOutput(sweep, sweep_output, sweep_request.output) ||
      RefuseEmptyOutput(rerun, rerun_output, rerun_request.output_file) ||
      RefuseEmptyOutput(merge, merge_output, merge_request.output)) {
    return storesep::cli::kExitInvalidInput;
  }

  try {
    if (*validate) return storesep::cli::RunValidate(validate_files, std::cout, std::cerr);
    if (*plan) {
      plan_request.estimate = !plan_no_estimate;
      return storesep::cli::RunPlan(plan_request, std::cout, std::cerr);
    }
    if (*sweep) return storesep::cli::RunSweep(sweep_request, std::cout, std::cerr, isatty(STDERR_FILENO) != 0);
    if (*merge) return storesep::cli::RunMerge(merge_request, std::cout, std::cerr);
    if (*status_command) return storesep::cli::RunStatus(status_request, std::cout, std::cerr);
    if (*run) {
      run_request.units = storesep::cli::ParseDisplayUnits(run_units);
      return storesep::cli::RunTrajectory(run_request, std::cout, std::cerr);
    }
    if (*rerun) {
      rerun_request.units = storesep::cli::ParseDisplayUnits(rerun_units);
      return storesep::cli::RerunStudyRun(rerun_request, std::cout, std::cerr);
    }
    if (*envelope) return storesep::cli::RunEnvelope(envelope_request, std::cout, std::cerr);
    if (*refine) return storesep::cli::RunRefine(refine_request, std::cout, std::cerr);
    if (*report) return storesep::cli::RunReport(report_request, std::cout, std::cerr);
    if (*survey_loads) return storesep::cli::RunSurveyLoads(loads_request, std::cout, std::cerr);
    if (*survey_flow) return storesep::cli::RunSurveyFlow(flow_request, std::cout, std::cerr);
    if (*survey_wing) return storesep::cli::RunSurveyWing(wing_request, std::cout, std::cerr);
    if (*schema) return storesep::cli::RunSchema(schema_request, std::cout, std::cerr);
  } catch (const storesep::InputError& error) {
    // A configuration the model cannot build, found by a command that does not name its file.
    std::cerr << "storesep: input error: " << error.Located() << '\n';
    return storesep::cli::kExitInvalidInput;
  } catch (const std::exception& error) {
    std::cerr << "storesep: internal error: " << error.what() << '\n';
    return storesep::cli::kExitInternalError;
  }
  return storesep::cli::kExitOk;
}
