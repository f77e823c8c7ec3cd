# Trajectory: store case set-up, aerodynamic loads on the moving store, integration of the
# equations of motion with events, time histories.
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
  PUBLIC storesep::clearance storesep::loads storesep::dynamics storesep::flow storesep::config
  PRIVATE storesep::compile_options)
