storesep_add_test(NAME clearance_distance_test
  SOURCES distance_test.cpp
  LIBS storesep::clearance
  LABELS verification)

storesep_add_test(NAME clearance_tracker_test
  SOURCES tracker_test.cpp separation_criteria_test.cpp
  LIBS storesep::clearance
  LABELS verification)
