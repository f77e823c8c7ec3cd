// The storesep command line: one program, one subcommand per job.

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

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

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& error) {
    return app.exit(error);  // CLI11 maps usage errors to a non-zero status and prints help
  }

  try {
    if (*validate) return storesep::cli::RunValidate(validate_files, std::cout, std::cerr);
  } catch (const std::exception& error) {
    std::cerr << "storesep: internal error: " << error.what() << '\n';
    return kExitInternalError;
  }
  return kExitOk;
}
