#pragma once
// What the four-wide pair sums have in common (physics/WaterPairsFourWide.hpp,
// physics/SoilPairsFourWide.hpp): the runs of up to four pairs of one kind out of a block of
// neighbours (neighbours/ForEachNeighbourFourWide.hpp), the neighbours' data gathered into AVX2
// lanes, and the lanes' terms taken back out one pair after the other, so that the sums add
// them in the order of the neighbours, as the pair-by-pair loops do. Compiled for AVX2 by GCC's
// target pragma: only a caller chosen by the CPU runs it.
#include "core/Inline.hpp"
#include "core/Types.hpp"
#include "neighbours/ForEachNeighbourFourWide.hpp"

#include <cstdint>

namespace sph {

#if defined(SPH_FOR_EACH_NEIGHBOUR_FOUR_WIDE)
#pragma GCC push_options
#pragma GCC target("avx2")

/// The doubles a[j[0..4)] in the lanes 0 to 3.
SPH_ALWAYS_INLINE inline __m256d gatherFour(const double* a, const std::uint32_t* j) {
  return _mm256_set_pd(a[j[3]], a[j[2]], a[j[1]], a[j[0]]);
}

/// The x and y of the vectors u[j[0..4)] in the lanes 0 to 3 of ux and uy.
template <int Dim>
SPH_ALWAYS_INLINE inline void gatherFourXY(const Vec<Dim>* u, const std::uint32_t* j, __m256d& ux,
                                           __m256d& uy) {
  const __m256d u02 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(u[j[0]].data())),
                                           _mm_loadu_pd(u[j[2]].data()), 1);
  const __m256d u13 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(u[j[1]].data())),
                                           _mm_loadu_pd(u[j[3]].data()), 1);
  ux = _mm256_unpacklo_pd(u02, u13);
  uy = _mm256_unpackhi_pd(u02, u13);
}

/// The z of the 3D vectors u[j[0..4)] in the lanes 0 to 3.
SPH_ALWAYS_INLINE inline __m256d gatherFourZ(const Vec<3>* u, const std::uint32_t* j) {
  return _mm256_set_pd(u[j[3]][2], u[j[2]][2], u[j[1]][2], u[j[0]][2]);
}

/// (u, w) of lane l: the (x, y) of pair l where u holds the x and w the y of four pairs.
SPH_ALWAYS_INLINE inline __m128d laneXY(__m256d u, __m256d w, std::uint32_t l) {
  const __m256d uw = (l & 1u) ? _mm256_unpackhi_pd(u, w) : _mm256_unpacklo_pd(u, w);
  return l < 2 ? _mm256_castpd256_pd128(uw) : _mm256_extractf128_pd(uw, 1);
}

/// Lane l of u.
SPH_ALWAYS_INLINE inline double laneOf(__m256d u, std::uint32_t l) {
  const __m128d half = l < 2 ? _mm256_castpd256_pd128(u) : _mm256_extractf128_pd(u, 1);
  return _mm_cvtsd_f64((l & 1u) ? _mm_unpackhi_pd(half, half) : half);
}

/// add(l) for the lanes l < lanes (1 to 4) in order, four without a branch.
template <class Add>
SPH_ALWAYS_INLINE inline void forEachLane(std::uint32_t lanes, Add&& add) {
  if (lanes == 4) {
    add(0u);
    add(1u);
    add(2u);
    add(3u);
  } else {
    add(0u);
    if (lanes > 1) add(1u);
    if (lanes > 2) add(2u);
  }
}

/// The pairs (i, index[q]) for q in [0, k), 0 < dist2[q] < (2h)^2, in the order of q: those of
/// the lanes' kind (wide(j)) four(j, r2, lanes) at a time, j[0..4) and their r^2 in the lanes of
/// r2, the last lanes unused where fewer than four are left in a run (they repeat lane 0's pair:
/// valid loads, their terms never to be added); the others one(j, r2), pair by pair.
template <class Wide, class One, class Four>
SPH_ALWAYS_INLINE inline void forEachRunOfFour(const std::uint32_t* index, const double* dist2,
                                               std::uint32_t k, Wide&& wide, One&& one,
                                               Four&& four) {
  std::uint32_t q = 0;
  while (q < k) {
    // Four wide pairs (most blocks) with one branch; else the next pair alone if it is not
    // wide, or the run of wide pairs up to four.
    std::uint32_t lanes = 4;
    if (q + 4 > k ||
        !(wide(index[q]) & wide(index[q + 1]) & wide(index[q + 2]) & wide(index[q + 3]))) {
      if (!wide(index[q])) {
        one(index[q], dist2[q]);
        ++q;
        continue;
      }
      lanes = 1;
      while (lanes < 3 && q + lanes < k && wide(index[q + lanes]))
        ++lanes;
    }
    // Four lanes straight from the buffers; fewer: the spare lanes repeat lane 0's pair.
    std::uint32_t spare[4];
    const std::uint32_t* j = index + q;
    __m256d r2;
    if (lanes == 4) {
      r2 = _mm256_loadu_pd(dist2 + q);
    } else {
      const auto at = [&](std::uint32_t l) SPH_ALWAYS_INLINE { return q + (l < lanes ? l : 0); };
      for (std::uint32_t l = 0; l < 4; ++l)
        spare[l] = index[at(l)];
      j = spare;
      r2 = _mm256_set_pd(dist2[at(3)], dist2[at(2)], dist2[at(1)], dist2[at(0)]);
    }
    four(j, r2, lanes);
    q += lanes;
  }
}

#pragma GCC pop_options
#endif

} // namespace sph
