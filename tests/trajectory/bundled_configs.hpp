#pragma once
// The bundled configurations (configs/) as JSON documents to modify and parse in trajectory tests.

#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/config/config_document.hpp"
#include "engine/config/json_file.hpp"

namespace storesep::trajectory::testing {

inline const std::filesystem::path kConfigs = std::filesystem::path(STORESEP_SOURCE_DIR) / "configs";

inline nlohmann::json Bundled(const std::string& name) {
  std::vector<std::string> errors;
  return *config::ReadJsonFile(kConfigs / name, name, errors);
}

/// Parses a (modified) document, failing the test on any diagnostic.
inline config::Configuration Parse(const nlohmann::json& document) {
  config::Diagnostics diagnostics;
  config::Configuration config = config::ParseConfiguration(document, diagnostics);
  EXPECT_TRUE(diagnostics.Empty()) << diagnostics.Format("test").front();
  return config;
}

}  // namespace storesep::trajectory::testing
