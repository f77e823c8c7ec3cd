storesep_add_test(NAME trajectory_simulate_test
  SOURCES simulate_test.cpp
  LIBS storesep::assembly storesep::trajectory storesep::config nlohmann_json::nlohmann_json
  LABELS verification)

storesep_add_test(NAME trajectory_store_aerodynamics_test
  SOURCES store_aerodynamics_test.cpp
  LIBS storesep::assembly storesep::trajectory storesep::config nlohmann_json::nlohmann_json
  LABELS verification)

storesep_add_test(NAME trajectory_clearance_test
  SOURCES clearance_trajectory_test.cpp
  LIBS storesep::assembly storesep::trajectory storesep::config nlohmann_json::nlohmann_json
  LABELS verification)

storesep_add_test(NAME trajectory_finned_store_alone_test
  SOURCES finned_store_alone_test.cpp
  LIBS storesep::assembly storesep::trajectory storesep::config nlohmann_json::nlohmann_json
  LABELS verification)

storesep_add_test(NAME trajectory_ejector_geometry_test
  SOURCES ejector_geometry_test.cpp
  LIBS storesep::assembly storesep::trajectory storesep::config nlohmann_json::nlohmann_json
  LABELS verification)

storesep_add_test(NAME trajectory_manoeuvring_release_test
  SOURCES manoeuvring_release_test.cpp
  LIBS storesep::assembly storesep::trajectory storesep::config nlohmann_json::nlohmann_json
  LABELS verification)

# History without the loads channels (no load evaluation per output time) and the allocation-free
# load evaluation (a counting malloc).
storesep_add_test(NAME trajectory_output_sampling_test
  SOURCES output_sampling_test.cpp
  LIBS storesep::assembly storesep::trajectory storesep::config nlohmann_json::nlohmann_json
  LABELS unit)

storesep_add_test(NAME trajectory_air_mass_histories_test
  SOURCES air_mass_histories_test.cpp
  LIBS storesep::assembly storesep::trajectory storesep::config nlohmann_json::nlohmann_json
  LABELS verification)
# The tabulated field against direct evaluation: interpolation error, and every bundled configuration's trajectory.
storesep_add_test(NAME trajectory_tabulated_field_test
  SOURCES tabulated_field_test.cpp
  LIBS storesep::assembly storesep::trajectory storesep::config nlohmann_json::nlohmann_json
  LABELS verification)
