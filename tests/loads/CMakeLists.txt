storesep_add_test(NAME loads_body_loads_test
  SOURCES body_loads_test.cpp
  LIBS storesep::loads
  LABELS verification)
