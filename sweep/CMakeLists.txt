# Study specs, planner, Monte Carlo sampling, AirframeFlow cache, TBB executor, HDF5 results.
# TBB and HDF5 live here, never in engine/.
find_package(HDF5 1.10 REQUIRED COMPONENTS C HL)

add_library(storesep_sweep
  build_info.cpp
  completion_log.cpp
  designs.cpp
  dispersion.cpp
  executor.cpp
  field_evaluation_policy.cpp
  flow_builder.cpp
  hashing.cpp
  hdf5_handles.cpp
  monte_carlo.cpp
  output_grid.cpp
  output_lock.cpp
  parameters.cpp
  planner.cpp
  progress_meter.cpp
  random_streams.cpp
  result_fields.cpp
  results_file.cpp
  shard_environment.cpp
  shard_merge.cpp
  shard_partition.cpp
  run_outcome.cpp
  sobol.cpp
  stored_run.cpp
  study_runner.cpp
  study_estimate.cpp
  study_spec.cpp
  study_status.cpp
)
add_library(storesep::sweep ALIAS storesep_sweep)
target_include_directories(storesep_sweep SYSTEM PUBLIC ${HDF5_INCLUDE_DIRS})
target_link_libraries(storesep_sweep
  PUBLIC storesep::assembly storesep::config storesep::flow storesep::trajectory Eigen3::Eigen nlohmann_json::nlohmann_json TBB::tbb ${HDF5_C_LIBRARIES}
         ${HDF5_HL_LIBRARIES}
  PRIVATE storesep::random123 Boost::headers storesep::compile_options)
target_compile_definitions(storesep_sweep PUBLIC ${HDF5_DEFINITIONS})

# Provenance of every results file (sweep/build_info.hpp): the target architecture the compiler
# resolved and the flags of the build.
string(TOUPPER "${CMAKE_BUILD_TYPE}" storesep_build_type_upper)
set(storesep_build_flags "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${storesep_build_type_upper}}")
set(storesep_target_arch "${CMAKE_SYSTEM_PROCESSOR}")
if(STORESEP_NATIVE)
  string(APPEND storesep_build_flags " -march=native")
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -march=native -Q --help=target
                  OUTPUT_VARIABLE storesep_target_help ERROR_QUIET)
  if(storesep_target_help MATCHES "-march=[ \t]+([^ \t\n]+)")
    set(storesep_target_arch "${CMAKE_SYSTEM_PROCESSOR} march=${CMAKE_MATCH_1}")
  endif()
endif()
string(STRIP "${storesep_build_flags}" storesep_build_flags)
set_source_files_properties(build_info.cpp PROPERTIES COMPILE_DEFINITIONS
  "STORESEP_VERSION=\"${PROJECT_VERSION}\";STORESEP_BUILD_TYPE=\"${CMAKE_BUILD_TYPE}\";STORESEP_TARGET_ARCH=\"${storesep_target_arch}\";STORESEP_BUILD_FLAGS=\"${storesep_build_flags}\"")
