# The wing-pylon lattice's dense LU (engine/flow/dense_lu.*): LAPACK dgetrf from Debian's
# single-threaded OpenBLAS (libopenblas-serial-dev), or Eigen's PartialPivLU without it.
# The serial variant is found by its own directory, not through /usr/lib/<arch>/libopenblas.so or
# libblas.so.3, which Debian's alternatives may point at the pthread/OpenMP variants (threads of
# their own under the sweep's TBB threads) or at the reference BLAS (slower than Eigen).
# Which library factors, and which kernels OpenBLAS chose for this CPU, at run time:
# flow::DenseLuBackend(), printed by `storesep --version` and as wing_pylon_bench's label.
option(STORESEP_OPENBLAS "Factor the lattice matrices with the serial OpenBLAS's dgetrf when it is installed" ON)
set(storesep_openblas_library "")
if(STORESEP_OPENBLAS)
  find_library(STORESEP_OPENBLAS_SERIAL_LIBRARY NAMES openblas
               PATHS /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/openblas-serial NO_DEFAULT_PATH)
  if(STORESEP_OPENBLAS_SERIAL_LIBRARY)
    set(storesep_openblas_library "${STORESEP_OPENBLAS_SERIAL_LIBRARY}")
    message(STATUS "Lattice LU: serial OpenBLAS ${STORESEP_OPENBLAS_SERIAL_LIBRARY}")
  else()
    message(STATUS "Lattice LU: Eigen PartialPivLU (no libopenblas-serial-dev in /usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/openblas-serial)")
  endif()
endif()
