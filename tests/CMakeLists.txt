# Test suite: CTest over GoogleTest, labelled unit / verification / regression / end_to_end.
add_subdirectory(geometry)
