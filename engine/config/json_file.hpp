#pragma once
// Reading a JSON document from disk with errors that name the file, line and column. A JSON-taking
// header: its users link nlohmann-json themselves (config_document.hpp says why).

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace storesep::config {

/// Parses the file at `path`. On failure returns nullopt and appends one message of the form
/// `FILE: cannot open ...`, `FILE: empty file ...` or `FILE:LINE:COLUMN: malformed JSON: ...`,
/// where FILE is `display_name`.
std::optional<nlohmann::json> ReadJsonFile(const std::filesystem::path& path, const std::string& display_name,
                                           std::vector<std::string>& errors);

/// As ReadJsonFile, for text already in memory.
std::optional<nlohmann::json> ParseJsonText(const std::string& text, const std::string& display_name,
                                            std::vector<std::string>& errors);

}  // namespace storesep::config
