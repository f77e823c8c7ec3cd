# GCC 12 with -march=native (AVX-512 hosts) reports "'__Y' may be used uninitialized" and
# "'__Y' is used uninitialized" inside avx512fintrin.h wherever Eigen's 512-bit packet code is
# inlined: the intrinsics start from a deliberately undefined vector (_mm512_undefined_pd). It is a
# false positive, GCC bug 105593 (https://gcc.gnu.org/bugzilla/show_bug.cgi?id=105593), fixed in
# GCC 13. The two warnings are turned off only in the translation units where it fires, only for
# GCC < 13 with STORESEP_NATIVE on; every other build (including STORESEP_NATIVE=OFF with GCC 12)
# still checks these files for uninitialised reads.
#
# A pragma in each file would work too (GCC 12 honours `#pragma GCC diagnostic` at the inlined
# call site), but the list here keeps the workaround out of the sources and in one place to delete.
#
# The list was taken from a clean build's log; if a change makes a new file trip the bug, the
# STORESEP_WARNINGS_AS_ERRORS build fails and the file belongs here.

set(storesep_gcc105593_sources
  storesep_flow engine/flow/body_source_fit.cpp
  storesep_flow engine/flow/dense_lu.cpp
  storesep_flow engine/flow/horseshoe_vortex.cpp
  storesep_flow engine/flow/source_strip_field.cpp
  storesep_flow engine/flow/wing_pylon_loads.cpp
  storesep_flow engine/flow/wing_pylon_solution.cpp
  storesep_loads engine/loads/body_loads.cpp
  storesep_loads engine/loads/source_doublet_body.cpp
  storesep_trajectory engine/trajectory/store_aerodynamics.cpp
  storesep_sweep sweep/study_spec.cpp
  flow_analytic_bodies_test tests/flow/analytic_bodies_test.cpp
  flow_reference_bodies_test tests/flow/reference_bodies_test.cpp
  flow_packet_atan2_test tests/flow/packet_atan2_test.cpp
  flow_dense_lu_test tests/flow/dense_lu_test.cpp
  flow_airframe_flow_test tests/flow_field/airframe_flow_test.cpp
  flow_body_source_fit_cache_test tests/flow_field/body_source_fit_cache_test.cpp
  flow_wing_pylon_flow_test tests/flow_field/wing_pylon_flow_test.cpp
  flow_wing_pylon_lattice_test tests/flow_field/wing_pylon_lattice_test.cpp
  flow_wing_pylon_assembly_test tests/flow_field/wing_pylon_assembly_test.cpp
  flow_wing_pylon_convergence_test tests/flow_field/wing_pylon_convergence_test.cpp
  flow_wing_pylon_asymmetric_test tests/flow_field/wing_pylon_asymmetric_test.cpp
  loads_body_loads_test tests/loads/body_loads_test.cpp
  loads_empennage_sampling_test tests/loads/empennage_sampling_test.cpp
  loads_source_doublet_test tests/loads/source_doublet_test.cpp
  loads_store_flow_test tests/loads/store_flow_test.cpp
  sweep_monte_carlo_test tests/sweep/monte_carlo_test.cpp
  wing_pylon_bench bench/wing_pylon_bench.cpp
)

# Call once every target of the list has been defined (targets that are not built, e.g. the tests
# with STORESEP_BUILD_TESTS=OFF, are skipped).
function(storesep_silence_gcc105593)
  if(NOT (STORESEP_NATIVE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13))
    return()
  endif()
  set(entries ${storesep_gcc105593_sources})
  while(entries)
    list(POP_FRONT entries target source)
    if(TARGET ${target})
      set_property(SOURCE ${PROJECT_SOURCE_DIR}/${source} TARGET_DIRECTORY ${target}
                   APPEND PROPERTY COMPILE_OPTIONS -Wno-maybe-uninitialized -Wno-uninitialized)
    endif()
  endwhile()
endfunction()
