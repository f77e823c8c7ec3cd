# Study specs, planner, Monte Carlo sampling, AirframeFlow cache, TBB executor, HDF5 results.
# TBB and HDF5 live here, never in engine/.
find_package(HDF5 1.10 REQUIRED COMPONENTS C HL)

add_library(storesep_sweep
  completion_log.cpp
  designs.cpp
  dispersion.cpp
  executor.cpp
  flow_builder.cpp
  hashing.cpp
  hdf5_handles.cpp
  monte_carlo.cpp
  output_grid.cpp
  parameters.cpp
  planner.cpp
  progress_meter.cpp
  random_streams.cpp
  results_file.cpp
  run_outcome.cpp
  sobol.cpp
  stored_run.cpp
  study_runner.cpp
  study_estimate.cpp
  study_spec.cpp
)
add_library(storesep::sweep ALIAS storesep_sweep)
target_include_directories(storesep_sweep SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(storesep_sweep
  PUBLIC storesep::assembly storesep::config storesep::flow storesep::trajectory Eigen3::Eigen nlohmann_json::nlohmann_json TBB::tbb ${HDF5_C_LIBRARIES}
         ${HDF5_HL_LIBRARIES}
  PRIVATE storesep::random123 Boost::headers storesep::compile_options)
target_compile_definitions(storesep_sweep PUBLIC ${HDF5_DEFINITIONS})
