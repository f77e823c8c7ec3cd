#pragma once
// Reads a configuration file (results_schema/config.schema.json is its contract) into plain
// structs: strict structure, unit conversion to SI, then semantic checks. Every problem in a file
// is reported, each naming the file, the JSON pointer and the rule.
//
// JSON-free: this is the API for tools and tests that load files. Code holding a parsed JSON
// document uses config_document.hpp (and links nlohmann-json itself).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/config/configuration.hpp"

namespace storesep::config {

struct LoadResult {
  std::optional<Configuration> configuration;  ///< set only when there are no errors
  std::vector<std::string> errors;             ///< formatted, one per broken rule
};

/// Reads and checks the file; messages name it as `display_name` (the path as the user typed it).
LoadResult LoadConfiguration(const std::filesystem::path& path, const std::string& display_name);
LoadResult LoadConfiguration(const std::filesystem::path& path);

}  // namespace storesep::config
