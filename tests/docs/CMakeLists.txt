# The documents and the checker derive from storesep's own tables (sweep/result_fields.cpp,
# engine/trajectory/history_channels.cpp, tools/storesep/exit_codes.cpp).
add_test(NAME docs_generated_tables_current
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/generated_blocks.py check $<TARGET_FILE:storesep>)
set_tests_properties(docs_generated_tables_current PROPERTIES LABELS unit)

add_test(NAME docs_result_fields_declared_once
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/check_field_declarations.py $<TARGET_FILE:storesep>)
set_tests_properties(docs_result_fields_declared_once PROPERTIES LABELS unit)
