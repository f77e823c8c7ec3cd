storesep_add_test(NAME flow_point_sources_test
  SOURCES point_sources_test.cpp dividing_streamline_test.cpp
  LIBS storesep::flow
  LABELS unit)
storesep_add_test(NAME flow_analytic_bodies_test
  SOURCES analytic_bodies_test.cpp
  LIBS storesep::flow
  LABELS verification)
storesep_add_test(NAME flow_reference_bodies_test
  SOURCES reference_bodies_test.cpp
  LIBS storesep::flow
  LABELS verification)
storesep_add_test(NAME flow_beskin_upwash_test
  SOURCES beskin_upwash_test.cpp
  LIBS storesep::flow
  LABELS verification)
storesep_add_test(NAME flow_prandtl_glauert_test
  SOURCES prandtl_glauert_test.cpp
  LIBS storesep::flow
  LABELS verification)
storesep_add_test(NAME flow_horseshoe_vortex_test
  SOURCES horseshoe_vortex_test.cpp
  LIBS storesep::flow
  LABELS verification)
storesep_add_test(NAME flow_source_strip_test
  SOURCES source_strip_test.cpp
  LIBS storesep::flow
  LABELS verification)
# Far-field rules of the source strips and the batched strip field against the exact sheets.
storesep_add_test(NAME flow_source_strip_far_field_test
  SOURCES source_strip_far_field_test.cpp
  LIBS storesep::flow
  LABELS verification)
# Batch-size checks of the batched kernels (they hold in release builds).
storesep_add_test(NAME flow_batch_size_checks_test
  SOURCES batch_size_checks_test.cpp
  LIBS storesep::flow
  LABELS unit)
# The packet atan2 of the source-strip kernel against long-double atan2l.
storesep_add_test(NAME flow_packet_atan2_test
  SOURCES packet_atan2_test.cpp
  LIBS storesep::flow
  LABELS unit)
# The tabulated field against closed-form fields (exactness, third-order convergence, rejection).
storesep_add_test(NAME flow_field_table_test
  SOURCES field_table_test.cpp
  LIBS storesep::flow
  LABELS unit)
# The lattice matrices' in-place LU (OpenBLAS dgetrf or Eigen): known solutions, condition numbers, threads.
storesep_add_test(NAME flow_dense_lu_test
  SOURCES dense_lu_test.cpp
  LIBS storesep::flow
  LABELS unit)
