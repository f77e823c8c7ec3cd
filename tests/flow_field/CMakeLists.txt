# The assembled airframe flow field on the bundled configurations.
storesep_add_test(NAME flow_airframe_flow_test
  SOURCES airframe_flow_test.cpp
  LIBS storesep::flow storesep::config
  LABELS verification)
