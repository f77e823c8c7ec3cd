#include "sweep/build_info.hpp"

namespace storesep::sweep {
namespace {

// The vector extensions the compiler was allowed to use, from its predefined macros: they decide
// which kernels (and which rounding of fused operations) the flow code runs.
std::string EnabledExtensions() {
  std::string extensions;
  const auto add = [&](const char* name) { extensions += (extensions.empty() ? "" : " ") + std::string(name); };
#ifdef __SSE4_2__
  add("sse4.2");
#endif
#ifdef __AVX__
  add("avx");
#endif
#ifdef __AVX2__
  add("avx2");
#endif
#ifdef __FMA__
  add("fma");
#endif
#ifdef __AVX512F__
  add("avx512f");
#endif
#ifdef __AVX512VL__
  add("avx512vl");
#endif
  return extensions.empty() ? "baseline" : extensions;
}

BuildInfo Make() {
  return {
      .software_version = STORESEP_VERSION,
      .build_type = STORESEP_BUILD_TYPE,
      .instruction_set = std::string(STORESEP_TARGET_ARCH) + " (" + EnabledExtensions() + ")",
      .build_flags = STORESEP_BUILD_FLAGS,
  };
}

}  // namespace

const BuildInfo& ThisBuild() {
  static const BuildInfo kBuild = Make();
  return kBuild;
}

}  // namespace storesep::sweep
