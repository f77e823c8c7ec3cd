#pragma once
// Transparent huge pages for the lattice's n^2 matrices (no frame). A freshly allocated matrix is
// written once, column after column: with 4 KiB pages its first touch took a tenth of the
// 3,072-vortex build and solve in page faults (perf), and a fresh 38 MB float copy 0.2 s of wall
// time on the loaded 2-core machine (0.01 s on huge pages). Where the kernel offers huge pages on
// request (THP "madvise"), the hint makes about 500 times fewer faults; elsewhere it is ignored.
// Only whole 2 MiB pages inside the block, and only before its first touch.

#include <cstdint>

#include <Eigen/Core>

#ifdef __linux__
#include <sys/mman.h>
#endif

namespace storesep::flow {

template <typename Scalar>
void AdviseHugePages(Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>& matrix) {
#ifdef __linux__
  constexpr std::uintptr_t kHugePage = std::uintptr_t{2} << 20;
  const auto bytes = static_cast<std::uintptr_t>(matrix.size()) * sizeof(Scalar);
  if (bytes < 2 * kHugePage) return;
  const auto begin = reinterpret_cast<std::uintptr_t>(matrix.data());
  const std::uintptr_t first = (begin + kHugePage - 1) & ~(kHugePage - 1);
  const std::uintptr_t last = (begin + bytes) & ~(kHugePage - 1);
  if (last > first) madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);  // a hint: failure is harmless
#else
  (void)matrix;
#endif
}

}  // namespace storesep::flow
