# Google Benchmark programs (not run as tests).
add_executable(dynamics_bench dynamics_bench.cpp)
target_link_libraries(dynamics_bench PRIVATE storesep::dynamics benchmark::benchmark storesep::compile_options)
add_executable(empennage_bench empennage_bench.cpp)
target_link_libraries(empennage_bench PRIVATE storesep::loads benchmark::benchmark storesep::compile_options)
add_executable(point_source_bench point_source_bench.cpp)
target_link_libraries(point_source_bench PRIVATE storesep::flow benchmark::benchmark storesep::compile_options)
