# Singularities (point sources, horseshoe vortices, source strips), body source fitting,
# wing-pylon lattice solve, AirframeFlow. Links Eigen and Boost.Math, and the serial OpenBLAS for
# the lattice's LU when found (cmake/StoresepOpenBlas.cmake; dense_lu.cpp only).
add_library(storesep_flow
  horseshoe_vortex.cpp
  source_strip.cpp
  source_strip_far_field.cpp
  source_strip_field.cpp
  source_strip_report.cpp
  point_sources.cpp
  dividing_streamline.cpp
  body_source_fit.cpp
  body_source_fit_cache.cpp
  beskin_upwash.cpp
  airframe_flow.cpp
  field_table.cpp
  field_table_region.cpp
  wing_pylon_layout.cpp
  wing_pylon_thickness.cpp
  wing_pylon_boundary.cpp
  wing_pylon_solution.cpp
  dense_lu.cpp
  wing_pylon_loads.cpp
  wing_pylon_field.cpp
  wing_pylon_split.cpp
  peak_local_mach.cpp
)
add_library(storesep::flow ALIAS storesep_flow)
target_link_libraries(storesep_flow PUBLIC storesep::geometry storesep::common PRIVATE storesep::compile_options)
# The point-source kernel vectorises only if sqrt has no errno side effect (errno is never read).
set_source_files_properties(point_sources.cpp PROPERTIES COMPILE_OPTIONS "-fno-math-errno")
if(storesep_openblas_library)
  target_link_libraries(storesep_flow PRIVATE "${storesep_openblas_library}")
  set_source_files_properties(dense_lu.cpp PROPERTIES COMPILE_DEFINITIONS STORESEP_OPENBLAS)
endif()
