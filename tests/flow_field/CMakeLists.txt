# The assembled airframe flow field on the bundled configurations.
storesep_add_test(NAME flow_airframe_flow_test
  SOURCES airframe_flow_test.cpp
  LIBS storesep::flow storesep::config
  LABELS verification)
# Wing-pylon vortex lattice and thickness strips (report 4.2.2-4.2.3).
storesep_add_test(NAME flow_wing_pylon_lattice_test
  SOURCES wing_pylon_lattice_test.cpp
  LIBS storesep::flow storesep::config
  LABELS verification)
storesep_add_test(NAME flow_wing_pylon_assembly_test
  SOURCES wing_pylon_assembly_test.cpp
  LIBS storesep::flow storesep::config
  LABELS verification)
storesep_add_test(NAME flow_wing_pylon_flow_test
  SOURCES wing_pylon_flow_test.cpp
  LIBS storesep::flow storesep::config
  LABELS verification)
storesep_add_test(NAME cli_survey_wing_test
  SOURCES wing_pylon_survey_test.cpp
  LIBS storesep::cli
  LABELS end_to_end)
# The peak local Mach number on the airframe surfaces: the method's own validity limit.
storesep_add_test(NAME flow_peak_local_mach_test
  SOURCES peak_local_mach_test.cpp
  LIBS storesep::flow
  LABELS verification)
# Lattice convergence on the reference wing (Richardson), bundled and default lattices within
# 0.5 % of it, thickness strips independent of their spanwise count.
storesep_add_test(NAME flow_wing_pylon_convergence_test
  SOURCES wing_pylon_convergence_test.cpp
  LIBS storesep::flow storesep::config
  LABELS verification)
# Sideslip and aircraft rotation: symmetric + antisymmetric lattice against the full-span solve,
# C_l_beta, C_l_p and C_L_q against lifting-line and thin-airfoil theory (issue 16).
storesep_add_test(NAME flow_wing_pylon_asymmetric_test
  SOURCES wing_pylon_asymmetric_test.cpp
  LIBS storesep::flow
  LABELS verification)
# Body source fits shared per (shape, Mach) across a study's flows: bit for bit fresh fits.
storesep_add_test(NAME flow_body_source_fit_cache_test
  SOURCES body_source_fit_cache_test.cpp
  LIBS storesep::flow storesep::config
  LABELS unit)
