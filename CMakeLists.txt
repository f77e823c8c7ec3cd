cmake_minimum_required(VERSION 3.25)
project(storesep VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Six-degree-of-freedom store separation trajectories at speeds up to the critical Mach number")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()
# RelWithDebInfo defaults to -O2 -g; trajectory tests need at least -O2.

set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(STORESEP_SANITIZE_ADDRESS "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(STORESEP_SANITIZE_THREAD "Build with ThreadSanitizer" OFF)
# On by default: storesep is built where it runs (tools/setup.sh), and the vectorised flow kernels
# are 2.4x faster with the host's instruction set (bench/trajectory_bench, BM_FinnedStoreTrajectory).
# Turn it off for binaries that must run on other CPUs; results then differ in the last bits.
option(STORESEP_NATIVE "Build with -march=native (binaries for this CPU only)" ON)
option(STORESEP_BUILD_TESTS "Build the test suite" ON)
option(STORESEP_BUILD_BENCH "Build the Google Benchmark programs in bench/" ON)
# Opt-in, clang only: libFuzzer harnesses for the JSON readers in tools/fuzz (tools/fuzz/README.md).
option(STORESEP_BUILD_FUZZERS "Build the libFuzzer harnesses in tools/fuzz (clang)" OFF)
# CI turns this on (tools/setup.sh with STORESEP_WERROR=1, set by .ci/run) so a new warning fails it.
option(STORESEP_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (-Werror)" OFF)

include(cmake/StoresepOptions.cmake)
include(cmake/StoresepDependencies.cmake)
include(cmake/StoresepGcc105593.cmake)
include(cmake/StoresepOpenBlas.cmake)

add_subdirectory(engine)
add_subdirectory(sweep)
add_subdirectory(analysis)
add_subdirectory(tools)

if(STORESEP_BUILD_TESTS)
  enable_testing()
  include(cmake/StoresepTesting.cmake)
  add_subdirectory(tests)
endif()

if(STORESEP_BUILD_BENCH)
  add_subdirectory(bench)
endif()

storesep_silence_gcc105593()
