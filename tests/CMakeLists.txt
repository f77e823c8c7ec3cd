# Test suite: CTest over GoogleTest, labelled unit / verification / regression / end_to_end.
add_subdirectory(geometry)
add_subdirectory(config)
add_subdirectory(cli)
add_subdirectory(flow)
add_subdirectory(dynamics)
add_subdirectory(loads)
add_subdirectory(flow_field)
add_subdirectory(sweep)
add_subdirectory(trajectory)
add_subdirectory(regression)

add_test(NAME layering_rules COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.cmake)
set_tests_properties(layering_rules PROPERTIES LABELS unit)
