#pragma once
// Reads a configuration file (results_schema/config.schema.json is its contract) into plain
// structs: strict structure, unit conversion to SI, then semantic checks. Every problem in a file
// is reported, each naming the file, the JSON pointer and the rule.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/config/configuration.hpp"
#include "engine/config/diagnostics.hpp"

namespace storesep::config {

/// Structure, units and semantic checks of a parsed document. Problems go to `diagnostics`; the
/// result is meaningful only when `diagnostics` stays empty.
Configuration ParseConfiguration(const nlohmann::json& document, Diagnostics& diagnostics);

struct LoadResult {
  std::optional<Configuration> configuration;  ///< set only when there are no errors
  std::vector<std::string> errors;             ///< formatted, one per broken rule
};

/// Reads and checks the file; messages name it as `display_name` (the path as the user typed it).
LoadResult LoadConfiguration(const std::filesystem::path& path, const std::string& display_name);
LoadResult LoadConfiguration(const std::filesystem::path& path);

}  // namespace storesep::config
