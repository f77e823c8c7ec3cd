# Singularities (point sources, horseshoe vortices, source strips), body source fitting,
# wing-pylon lattice solve, AirframeFlow. Links Eigen and Boost.Math only.
add_library(storesep_flow
)
add_library(storesep::flow ALIAS storesep_flow)
target_link_libraries(storesep_flow PUBLIC storesep::geometry storesep::common PRIVATE storesep::compile_options)
