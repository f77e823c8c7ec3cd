# Store loads from the velocity field seen by the store: body (report 5.2), empennage (5.3, App. I).
add_library(storesep_loads
  body_loads.cpp
  body_stations.cpp
  elliptic_near_unit_modulus.cpp
  fin_lift_slope.cpp
  store_flow.cpp
  source_doublet_body.cpp
  source_doublet_selection.cpp
  empennage_span_loading.cpp
  empennage_sampling.cpp
  empennage_loads.cpp
)
add_library(storesep::loads ALIAS storesep_loads)
target_link_libraries(storesep_loads PUBLIC storesep::flow storesep::geometry storesep::common PRIVATE storesep::compile_options)
