#include "physics/PairsFourWideChoice.hpp"

#include "core/Error.hpp"

#include <cstdlib>
#include <string>

namespace sph {

bool pairsFourWideFor(const char* simd, bool cpuHasAvx2) {
  const std::string asked = simd ? simd : "";
  if (!asked.empty() && asked != "avx2" && asked != "sse2")
    throw InputError("environment variable SPH_SIMD: '" + asked +
                     "' is neither sse2 nor avx2 (share/docs/sphSolve.md)");
#if defined(SPH_PAIRS_FOUR_WIDE)
  return asked != "sse2" && cpuHasAvx2;
#else
  (void)cpuHasAvx2;
  return false;
#endif
}

bool pairsFourWideChosen() {
#if defined(SPH_PAIRS_FOUR_WIDE)
  const bool avx2 = __builtin_cpu_supports("avx2");
#else
  const bool avx2 = false;
#endif
  static const bool chosen = pairsFourWideFor(std::getenv("SPH_SIMD"), avx2);
  return chosen;
}

} // namespace sph
