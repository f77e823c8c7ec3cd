storesep_add_test(NAME trajectory_simulate_test
  SOURCES simulate_test.cpp
  LIBS storesep::trajectory storesep::config
  LABELS verification)
