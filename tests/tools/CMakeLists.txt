# The Python post-processing tools (tools/storesep_results.py, plot_trajectory.py, plot_loads.py)
# on a tiny study, a single-run file and a loads survey made here with the built storesep.
add_test(NAME tools_python_plots
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_plots.py $<TARGET_FILE:storesep>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch/plots)
set_tests_properties(tools_python_plots PROPERTIES LABELS end_to_end)
storesep_test_timeout(tools_python_plots 300)
# `storesep report`: exit codes, a self-contained page, and its rendering in headless Chromium
# (skipped, exit 77, where Debian's chromium is not installed).
add_test(NAME tools_report_html
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_report.py $<TARGET_FILE:storesep>
          ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scratch/report)
set_tests_properties(tools_report_html PROPERTIES LABELS end_to_end SKIP_RETURN_CODE 77)
storesep_test_timeout(tools_report_html 400)
# tools/tsan_triage.py (the TSan step of tools/test.sh --sanitize): which reports are TBB's unseen
# bookkeeping and which are findings, on reports abridged from a real run.
add_test(NAME tools_tsan_triage
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_tsan_triage.py ${PROJECT_SOURCE_DIR}/tools/tsan_triage.py)
set_tests_properties(tools_tsan_triage PROPERTIES LABELS unit)
storesep_test_timeout(tools_tsan_triage 60)
