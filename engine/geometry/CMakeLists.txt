# Aircraft and store description: body shapes, frames, Mach stretch.
add_library(storesep_geometry
  aircraft_description.cpp
  airframe_description.cpp
  body_profile.cpp
  wing_geometry.cpp
)
add_library(storesep::geometry ALIAS storesep_geometry)
target_link_libraries(storesep_geometry PUBLIC storesep::common Boost::headers PRIVATE storesep::compile_options)
