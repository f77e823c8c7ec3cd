# engine/assembly: configuration structs converted into the physics layers' own inputs.
storesep_add_test(NAME assembly_option_conversion_test
  SOURCES option_conversion_test.cpp
  LIBS storesep::assembly
  LABELS unit)

storesep_add_test(NAME assembly_flow_key_test
  SOURCES flow_key_test.cpp
  LIBS storesep::assembly
  LABELS unit)

storesep_add_test(NAME assembly_flight_resolution_test
  SOURCES flight_resolution_test.cpp
  LIBS storesep::assembly
  LABELS unit)

storesep_add_test(NAME assembly_clearance_model_memo_test
  SOURCES clearance_model_memo_test.cpp
  LIBS storesep::assembly
  LABELS unit)
