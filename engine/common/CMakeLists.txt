# Small header-only types shared by every layer: vectors, units, frames.
add_library(storesep_common INTERFACE)
add_library(storesep::common ALIAS storesep_common)
target_include_directories(storesep_common INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(storesep_common INTERFACE Eigen3::Eigen storesep::compile_options)
