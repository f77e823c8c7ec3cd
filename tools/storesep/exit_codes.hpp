#pragma once
// Exit statuses and input handling shared by the storesep subcommands.

#include <optional>
#include <ostream>
#include <string>

#include "engine/config/config_reader.hpp"

namespace storesep::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternalError = 1;
inline constexpr int kExitInvalidInput = 2;

/// Loads a configuration; on failure prints every error to `err` and returns nullopt (the
/// caller then exits with kExitInvalidInput).
inline std::optional<config::Configuration> LoadConfigurationOrReport(const std::string& file, std::ostream& err) {
  config::LoadResult loaded = config::LoadConfiguration(file);
  for (const auto& error : loaded.errors) err << error << '\n';
  return std::move(loaded.configuration);
}

}  // namespace storesep::cli
