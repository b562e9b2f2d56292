#pragma once
// Whether the pair passes take their pairs four at a time in AVX2 lanes: the water pass's
// water-water pairs (physics/WaterPairsFourWide.hpp) and the soil pass's soil-soil pairs
// (physics/SoilPairsFourWide.hpp), one choice for both, made once at start-up from the CPU and
// the environment variable SPH_SIMD (share/docs/sphSolve.md). Every width gives the same bits.
#include "kernels/KernelFourWide.hpp"
#include "neighbours/ForEachNeighbourFourWide.hpp"

#if defined(SPH_KERNEL_FOUR_WIDE) && defined(SPH_FOR_EACH_NEIGHBOUR_FOUR_WIDE)
#define SPH_PAIRS_FOUR_WIDE 1
#endif

namespace sph {

/// How a pair pass takes its pairs of one kind: as the CPU allows (four at a time with AVX2,
/// pairsFourWideChosen(), else two), one, two or four at a time. Every way gives the same bits;
/// a width the build or the kernel lacks falls back to the next narrower one.
enum class PairLanes { ByCpu, One, Two, Four };

/// Whether the passes take their pairs four at a time: the CPU has AVX2 and SPH_SIMD is unset or
/// "avx2" (SPH_SIMD=sse2 keeps the two-wide pairs of any x86-64). Decided once, at the first
/// call; an unknown SPH_SIMD is an InputError.
bool pairsFourWideChosen();

/// The choice of pairsFourWideChosen for SPH_SIMD's value simd (null where unset) on a CPU with
/// AVX2 or without: false in a build without the four-wide pairs.
bool pairsFourWideFor(const char* simd, bool cpuHasAvx2);

} // namespace sph
