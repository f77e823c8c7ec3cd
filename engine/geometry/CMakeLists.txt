# Aircraft and store description: body shapes, frames, Mach stretch.
add_library(storesep_geometry
  body_profile.cpp
)
add_library(storesep::geometry ALIAS storesep_geometry)
target_link_libraries(storesep_geometry PUBLIC storesep::common Boost::headers PRIVATE storesep::compile_options)
