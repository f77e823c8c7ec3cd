// The storesep command line: one program, one subcommand per job.

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "tools/storesep/run_command.hpp"
#include "tools/storesep/survey_flow_command.hpp"
#include "tools/storesep/validate_command.hpp"

namespace {

// Exit statuses shared by every subcommand.
constexpr int kExitOk = 0;
constexpr int kExitInternalError = 1;

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"storesep: six-degree-of-freedom store separation trajectories up to the critical Mach number"};
  app.set_version_flag("--version", std::string("storesep ") + STORESEP_VERSION + " (" + STORESEP_BUILD_TYPE + ")");
  app.require_subcommand(1);

  std::vector<std::string> validate_files;
  CLI::App* validate = app.add_subcommand("validate", "Check configuration files; print a summary or every error");
  validate->add_option("files", validate_files, "Configuration JSON files")->required();

  CLI::App* survey = app.add_subcommand("survey", "Evaluate the flow field or loads without a trajectory");
  survey->require_subcommand(1);
  storesep::cli::SurveyFlowRequest flow_request;
  CLI::App* survey_flow = survey->add_subcommand("flow", "Perturbation velocity of the airframe at surveyed points");
  survey_flow->add_option("config", flow_request.config_file, "Configuration JSON file")->required();
  survey_flow->add_option("--mach", flow_request.mach, "Mach number (default: the config's)");
  survey_flow->add_option("--alpha-deg", flow_request.alpha_deg, "Aircraft angle of attack, degrees (default: the config's)");
  survey_flow->add_option("--points", flow_request.points_file,
                          "CSV of field points with header xi_m,eta_m,zeta_m or xi_ft,eta_ft,zeta_ft")->required();
  survey_flow->add_option("--components", flow_request.components, "Only these components (comma-separated)")
      ->delimiter(',');
  survey_flow->add_flag("--json", flow_request.json, "Print one JSON object");

  storesep::cli::RunRequest run_request;
  CLI::App* run = app.add_subcommand("run", "One trajectory of the configuration's released store");
  run->add_option("config", run_request.config_file, "Configuration JSON file")->required();
  run->add_option("-o,--output", run_request.output_file, "Write the time history (.csv)");
  run->add_flag("--json", run_request.json, "Print the summary and history as one JSON object");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);  // CLI11 maps usage errors to a non-zero status and prints help
  }

  try {
    if (*validate) return storesep::cli::RunValidate(validate_files, std::cout, std::cerr);
    if (*run) return storesep::cli::RunTrajectory(run_request, std::cout, std::cerr);
    if (*survey_flow) return storesep::cli::RunSurveyFlow(flow_request, std::cout, std::cerr);
  } catch (const std::exception& error) {
    std::cerr << "storesep: internal error: " << error.what() << '\n';
    return kExitInternalError;
  }
  return kExitOk;
}
