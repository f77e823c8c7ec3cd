#pragma once
// What built this program: version, build type, the instruction set the compiler targeted and
// the compile flags. Every results file records them (root attributes), because a -march=native
// build's results differ from a portable build's in the last bits, so `storesep rerun` can be
// bit-identical only with a build that targets the same instruction set with the same flags.
//
// Thread safety: immutable after static initialisation.

#include <string>

namespace storesep::sweep {

struct BuildInfo {
  std::string software_version;  ///< e.g. "0.1.0"
  std::string build_type;        ///< e.g. "RelWithDebInfo"
  std::string instruction_set;   ///< e.g. "x86-64 march=znver3 (sse4.2 avx avx2 fma avx512f)"
  std::string build_flags;       ///< the C++ compile flags of the physics code
};

const BuildInfo& ThisBuild();

}  // namespace storesep::sweep
