# Command-line entry point and its subcommands (CLI11 lives here, nowhere in engine/).
add_library(storesep_cli
  storesep/critical_mach_report.cpp
  storesep/display_units.cpp
  storesep/envelope_command.cpp
  storesep/exit_codes.cpp
  storesep/merge_command.cpp
  storesep/plan_command.cpp
  storesep/points_csv.cpp
  storesep/refine_command.cpp
  storesep/report_command.cpp
  storesep/rerun_command.cpp
  storesep/schema_command.cpp
  storesep/status_command.cpp
  storesep/run_command.cpp
  storesep/survey_flow_command.cpp
  storesep/survey_loads_command.cpp
  storesep/trajectory_h5.cpp
  storesep/trajectory_report.cpp
  storesep/survey_wing_command.cpp
  storesep/sweep_command.cpp
  storesep/validate_command.cpp
)
add_library(storesep::cli ALIAS storesep_cli)
# `storesep report` runs tools/storesep_report.py with Debian's interpreter (h5py, numpy, pandas and
# matplotlib from apt), never whatever python3 is first on the PATH at run time (a pyenv or venv
# without them); CMake's own search is the fallback where /usr/bin/python3 does not exist.
find_program(STORESEP_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH
             DOC "Python interpreter of storesep report (Debian's /usr/bin/python3)")
if(NOT STORESEP_PYTHON3)
  find_package(Python3 COMPONENTS Interpreter REQUIRED)
  set(STORESEP_PYTHON3 "${Python3_EXECUTABLE}" CACHE FILEPATH "Python interpreter of storesep report" FORCE)
endif()
message(STATUS "storesep report runs ${STORESEP_PYTHON3}")
set_source_files_properties(storesep/report_command.cpp PROPERTIES COMPILE_DEFINITIONS
  "STORESEP_PYTHON3=\"${STORESEP_PYTHON3}\";STORESEP_REPORT_SCRIPT=\"${PROJECT_SOURCE_DIR}/tools/storesep_report.py\"")
# The subcommands print and read JSON themselves (nlohmann), besides what sweep uses it for.
target_link_libraries(storesep_cli PUBLIC storesep::analysis storesep::sweep nlohmann_json::nlohmann_json)
target_link_libraries(storesep_cli PUBLIC storesep::assembly storesep::config storesep::flow storesep::trajectory PRIVATE storesep::compile_options)

add_executable(storesep storesep/main.cpp)
target_link_libraries(storesep PRIVATE storesep::cli CLI11::CLI11 storesep::compile_options)

if(STORESEP_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
