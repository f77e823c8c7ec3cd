storesep_add_test(NAME regression_report_trajectories_test
  SOURCES report_trajectories_test.cpp
  LIBS storesep::assembly storesep::trajectory storesep::config nlohmann_json::nlohmann_json
  LABELS regression)
