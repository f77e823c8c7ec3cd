# JSON configuration -> plain parameter structs; the only engine code that sees nlohmann-json.
add_library(storesep_config
  clearance_reader.cpp
  config_checks.cpp
  config_reader.cpp
  json_file.cpp
  json_reader.cpp
)
add_library(storesep::config ALIAS storesep_config)
target_link_libraries(storesep_config
  PUBLIC storesep::geometry storesep::common nlohmann_json::nlohmann_json
  PRIVATE storesep::compile_options)
