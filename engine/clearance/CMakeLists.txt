# Clearance: store-to-airframe distance (exact bodies of revolution, lofted wing and pylon meshes
# with a bounding-volume hierarchy), minimum distance over a trajectory, safe-separation criteria.
add_library(storesep_clearance
  airframe_clearance_model.cpp
  body_of_revolution_surface.cpp
  clearance_tracker.cpp
  lifting_surface_mesh.cpp
  meridian.cpp
  separation_criteria.cpp
  store_surface.cpp
  triangle_mesh_surface.cpp
)
add_library(storesep::clearance ALIAS storesep_clearance)
target_link_libraries(storesep_clearance PUBLIC storesep::geometry storesep::common Boost::headers
  PRIVATE storesep::compile_options)
