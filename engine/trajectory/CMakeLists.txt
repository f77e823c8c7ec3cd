# Trajectory: the store case (plain physics data), aerodynamic loads on the moving store,
# integration of the equations of motion with events, time histories. It takes its own option
# structs (trajectory_options.hpp) and never sees the configuration: engine/assembly builds a
# StoreCase from one.
add_library(storesep_trajectory
  history_channels.cpp
  history_recorder.cpp
  simulate.cpp
  store_aerodynamics.cpp
  store_case.cpp
  trajectory_clearance.cpp
  trajectory_result.cpp
)
add_library(storesep::trajectory ALIAS storesep_trajectory)
target_link_libraries(storesep_trajectory
  PUBLIC storesep::clearance storesep::loads storesep::dynamics storesep::flow
  PRIVATE storesep::compile_options)
