# End-to-end: the storesep program on the bundled configurations.
add_test(NAME cli_validate_bundled_configs
  COMMAND storesep validate
    ${PROJECT_SOURCE_DIR}/configs/single_sc_unfinned.json ${PROJECT_SOURCE_DIR}/configs/single_sc_finned.json
    ${PROJECT_SOURCE_DIR}/configs/single_sb_finned.json ${PROJECT_SOURCE_DIR}/configs/ter_sc.json
    ${PROJECT_SOURCE_DIR}/configs/mer_fuselage.json ${PROJECT_SOURCE_DIR}/configs/wing_only.json
    ${PROJECT_SOURCE_DIR}/configs/store_alone.json ${PROJECT_SOURCE_DIR}/configs/canted_ejectors.json
    ${PROJECT_SOURCE_DIR}/configs/pullup_canted_ejectors.json ${PROJECT_SOURCE_DIR}/configs/studies/manoeuvre_study.json
    ${PROJECT_SOURCE_DIR}/configs/studies/smoke_study.json ${PROJECT_SOURCE_DIR}/configs/studies/lhs_envelope.json
    ${PROJECT_SOURCE_DIR}/configs/studies/released_store_zip.json ${PROJECT_SOURCE_DIR}/configs/studies/envelope_example.json)
set_tests_properties(cli_validate_bundled_configs PROPERTIES LABELS end_to_end)

storesep_add_test(NAME cli_validate_test
  SOURCES validate_command_test.cpp
  LIBS storesep::cli
  LABELS end_to_end)

storesep_add_test(NAME cli_display_units_test
  SOURCES display_units_test.cpp
  LIBS storesep::cli
  LABELS unit)

storesep_add_test(NAME cli_survey_flow_test
  SOURCES survey_flow_test.cpp
  LIBS storesep::cli
  LABELS end_to_end)

storesep_add_test(NAME cli_survey_loads_test
  SOURCES survey_loads_test.cpp
  LIBS storesep::cli
  LABELS end_to_end)

add_test(NAME cli_run_h5py
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_run_h5.py $<TARGET_FILE:storesep>
          ${PROJECT_SOURCE_DIR}/configs/single_sc_unfinned.json)
set_tests_properties(cli_run_h5py PROPERTIES LABELS end_to_end)

# `run --json` "timing_s" and --field-evaluation (issue 17).
add_test(NAME cli_run_timing
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_run_timing.py $<TARGET_FILE:storesep>
          ${PROJECT_SOURCE_DIR}/configs/single_sc_finned.json ${CMAKE_CURRENT_BINARY_DIR}/scratch/run_timing)
set_tests_properties(cli_run_timing PROPERTIES LABELS end_to_end)

add_test(NAME cli_failed_run_is_undetermined
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_failed_run.py $<TARGET_FILE:storesep>
          ${PROJECT_SOURCE_DIR}/configs/single_sc_finned.json)
set_tests_properties(cli_failed_run_is_undetermined PROPERTIES LABELS end_to_end)

# The method's own limit (critical Mach) in run, survey wing and survey flow.
storesep_add_test(NAME cli_critical_mach_test
  SOURCES critical_mach_test.cpp
  LIBS storesep::cli
  LABELS end_to_end)

# Every subcommand's --help shows each option's default (issue 13).
add_test(NAME cli_help_shows_defaults
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_help_defaults.py $<TARGET_FILE:storesep>)
set_tests_properties(cli_help_shows_defaults PROPERTIES LABELS end_to_end)

# Issue 14: a seeded mutation run over the bundled configs and study specs through validate, run and
# plan; any signal, timeout, unlisted exit code, exit 1 or unlocated exit 2 fails (a few hundred cases).
add_test(NAME cli_fuzz_inputs
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_fuzz_inputs.py $<TARGET_FILE:storesep>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch/fuzz --cases 300 --seed 14)
set_tests_properties(cli_fuzz_inputs PROPERTIES LABELS "end_to_end;fuzz")
storesep_test_timeout(cli_fuzz_inputs 600)

# Every status storesep returns is in `storesep schema exit-codes` for that subcommand (a command line
# CLI11 rejects is exit 2, not CLI11's 104-114), and the README's prose agrees with the table.
add_test(NAME cli_exit_codes_documented
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_exit_codes.py $<TARGET_FILE:storesep> ${PROJECT_SOURCE_DIR}/README.md)
set_tests_properties(cli_exit_codes_documented PROPERTIES LABELS unit)

# Configurations the model cannot build are input errors (exit 2), not internal errors (issue 14).
storesep_add_test(NAME cli_build_input_errors_test
  SOURCES build_input_errors_test.cpp
  LIBS storesep::cli
  LABELS end_to_end)
