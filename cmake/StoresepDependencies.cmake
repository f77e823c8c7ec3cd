# Every dependency comes from Debian 12 packages (tools/setup.sh installs them).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only parts: Math (elliptic integrals, distributions), Odeint
find_package(TBB 2021 REQUIRED)
find_package(HDF5 1.10 REQUIRED COMPONENTS C)

# Random123 is header-only and ships no CMake config file.
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
add_library(storesep_random123 INTERFACE)
add_library(storesep::random123 ALIAS storesep_random123)
target_include_directories(storesep_random123 SYSTEM INTERFACE ${RANDOM123_INCLUDE_DIR})

if(STORESEP_BUILD_TESTS)
  find_package(GTest 1.12 REQUIRED)
endif()
if(STORESEP_BUILD_BENCH)
  find_package(benchmark 1.7 REQUIRED)
endif()
