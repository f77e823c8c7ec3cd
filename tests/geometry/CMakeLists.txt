storesep_add_test(NAME geometry_body_profile_test
  SOURCES body_profile_test.cpp
  LIBS storesep::geometry
  LABELS unit)
