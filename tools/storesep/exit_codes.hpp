#pragma once
// The exit statuses of every storesep subcommand, defined once. `storesep schema exit-codes`
// prints this table and a test checks the README's table against it.

#include <optional>
#include <ostream>
#include <span>
#include <string>

#include "engine/config/config_reader.hpp"

namespace storesep::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternalError = 1;
inline constexpr int kExitInvalidInput = 2;
inline constexpr int kExitRunsFailed = 3;
/// The same status for a study that is not complete: `merge --allow-partial` wrote a file with runs
/// missing, `status` found runs not yet done (a failed run counts as done).
inline constexpr int kExitIncomplete = kExitRunsFailed;
inline constexpr int kExitNotReproduced = 4;

struct ExitCodeDefinition {
  int code;
  const char* name;         ///< e.g. "invalid_input"
  const char* meaning;      ///< one sentence for the README
  const char* subcommands;  ///< which subcommands return it
};

std::span<const ExitCodeDefinition> ExitCodeDefinitions();

/// Loads a configuration; on failure prints every error to `err` and returns nullopt (the
/// caller then exits with kExitInvalidInput).
inline std::optional<config::Configuration> LoadConfigurationOrReport(const std::string& file, std::ostream& err) {
  config::LoadResult loaded = config::LoadConfiguration(file);
  for (const auto& error : loaded.errors) err << error << '\n';
  return std::move(loaded.configuration);
}

}  // namespace storesep::cli
