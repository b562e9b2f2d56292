#pragma once
// The gather loop of neighbours/ForEachNeighbour.hpp (forEachNeighbourBlock) for AVX2 code: the
// cut-off test of four candidates at once (2D), compacted by a table of lane permutations, the
// same neighbours with the same r^2 (x^2 + y^2, as squaredNorm adds them) in the same order.
// Compiled for AVX2 by GCC's target pragma: only a caller chosen by the CPU runs it
// (physics/WaterPairsFourWide.hpp). It takes the cell ranges gathered beforehand
// (CellList::forEachNeighbourRange), since an AVX2 lambda cannot be inlined into the
// portable build's loops.
#include "core/Inline.hpp"
#include "core/Types.hpp"
#include "neighbours/ForEachNeighbour.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__)
#include <immintrin.h>
#define SPH_FOR_EACH_NEIGHBOUR_FOUR_WIDE 1
#endif

namespace sph {

#if defined(SPH_FOR_EACH_NEIGHBOUR_FOUR_WIDE)

/// For each 4-bit mask of candidates inside the cut-off: the lanes set, in order (lane), the
/// 32-bit halves of their doubles (half, for a permutation of four doubles) and their number.
struct FourLaneCompaction {
  alignas(16) std::array<std::array<std::int32_t, 4>, 16> lane{};
  alignas(32) std::array<std::array<std::int32_t, 8>, 16> half{};
  std::array<std::uint32_t, 16> count{};
};

constexpr FourLaneCompaction makeFourLaneCompaction() {
  FourLaneCompaction t;
  for (int m = 0; m < 16; ++m) {
    int n = 0;
    for (int l = 0; l < 4; ++l)
      if (m & (1 << l)) {
        t.lane[m][n] = l;
        t.half[m][2 * n] = 2 * l;
        t.half[m][2 * n + 1] = 2 * l + 1;
        ++n;
      }
    t.count[m] = static_cast<std::uint32_t>(n);
  }
  return t;
}

inline constexpr FourLaneCompaction kFourLaneCompaction = makeFourLaneCompaction();

/// The neighbour buffers of forEachNeighbourBlockFourWide: kNeighbourBuffer entries and the
/// three that a compacting store of four lanes may write past the last one.
inline constexpr std::uint32_t kNeighbourBufferFourWide = kNeighbourBuffer + 4;

/// The cell ranges around a particle, begin and end by turns.
template <int Dim>
using NeighbourRanges = std::array<std::uint32_t, 2 * CellList<Dim>::kBlockCells>;

/// The cell ranges around xi (CellList::forEachNeighbourRange, in its order) into range, for
/// forEachNeighbourBlockFourWide; returns their number times 2. Portable code: the pass gathers
/// them before its one call into the AVX2 code a particle.
template <int Dim, HaloMode Mode>
SPH_ALWAYS_INLINE inline int neighbourRangesAround(const CellList<Dim>& cells, const Vec<Dim>& xi,
                                                   NeighbourRanges<Dim>& range) {
  int n = 0;
  cells.template forEachNeighbourRange<Mode>(xi, [&](std::uint32_t b, std::uint32_t e)
                                                     SPH_ALWAYS_INLINE {
                                                       range[static_cast<std::size_t>(n++)] = b;
                                                       range[static_cast<std::size_t>(n++)] = e;
                                                     });
  return n;
}

#pragma GCC push_options
#pragma GCC target("avx2")

/// neighboursAmong (neighbours/ForEachNeighbour.hpp), four candidates at a time in 2D; index
/// and dist2 must have room for three entries past the last neighbour.
template <int Dim>
SPH_ALWAYS_INLINE inline std::uint32_t
neighboursAmongFourWide(const Vec<Dim>* x, const Vec<Dim>& xi, double support2, std::uint32_t b,
                        std::uint32_t e, std::uint32_t* index, double* dist2) {
  if constexpr (Dim != 2) {
    return neighboursAmong<Dim>(x, xi, support2, b, e, index, dist2);
  } else {
    std::uint32_t k = 0, j = b;
    const __m256d xi4 = _mm256_broadcast_pd(reinterpret_cast<const __m128d*>(xi.data()));
    const __m256d cut = _mm256_set1_pd(support2), zero = _mm256_setzero_pd();
    for (; j + 3 < e; j += 4) {
      const double* xj = x[j].data();
      const __m256d d01 = _mm256_sub_pd(xi4, _mm256_loadu_pd(xj));
      const __m256d d23 = _mm256_sub_pd(xi4, _mm256_loadu_pd(xj + 4));
      const __m256d s01 = _mm256_mul_pd(d01, d01), s23 = _mm256_mul_pd(d23, d23);
      // x^2 + y^2 of the candidates 0, 2, 1, 3, then in order.
      const __m256d r2 = _mm256_permute4x64_pd(
          _mm256_add_pd(_mm256_unpacklo_pd(s01, s23), _mm256_unpackhi_pd(s01, s23)), 0xD8);
      const auto in = static_cast<unsigned>(_mm256_movemask_pd(
          _mm256_and_pd(_mm256_cmp_pd(r2, cut, _CMP_LT_OQ), _mm256_cmp_pd(r2, zero, _CMP_GT_OQ))));
      const __m128i lanes =
          _mm_load_si128(reinterpret_cast<const __m128i*>(kFourLaneCompaction.lane[in].data()));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(index + k),
                       _mm_add_epi32(_mm_set1_epi32(static_cast<int>(j)), lanes));
      const __m256i halves =
          _mm256_load_si256(reinterpret_cast<const __m256i*>(kFourLaneCompaction.half[in].data()));
      _mm256_storeu_pd(dist2 + k,
                       _mm256_castps_pd(_mm256_permutevar8x32_ps(_mm256_castpd_ps(r2), halves)));
      k += kFourLaneCompaction.count[in];
    }
    return k + neighboursAmong<Dim>(x, xi, support2, j, e, index + k, dist2 + k);
  }
}

/// forEachNeighbourBlock over the cell ranges [range[2q], range[2q + 1]) for q < n/2:
/// block(index, dist2, k) for the particles j = index[0..k) with 0 < r2 = dist2[q] < support2,
/// in the ranges' order, once per particle or more often where more than kNeighbourBuffer -
/// kCandidateBlock neighbours crowd.
template <int Dim, class Block>
SPH_ALWAYS_INLINE inline void
forEachNeighbourBlockFourWide(const Vec<Dim>* x, const Vec<Dim>& xi, double support2,
                              const std::uint32_t* range, int n, Block&& block) {
  alignas(16) std::uint32_t index[kNeighbourBufferFourWide];
  alignas(32) double dist2[kNeighbourBufferFourWide];
  std::uint32_t k = 0;
  for (int r = 0; r < n; r += 2) {
    const std::uint32_t begin = range[r], end = range[r + 1];
    for (std::uint32_t b = begin; b < end; b += kCandidateBlock) {
      if (k + kCandidateBlock > kNeighbourBuffer) {
        block(static_cast<const std::uint32_t*>(index), static_cast<const double*>(dist2), k);
        k = 0;
      }
      const std::uint32_t e = std::min(end, b + kCandidateBlock);
      k += neighboursAmongFourWide<Dim>(x, xi, support2, b, e, index + k, dist2 + k);
    }
  }
  if (k > 0) block(static_cast<const std::uint32_t*>(index), static_cast<const double*>(dist2), k);
}

#pragma GCC pop_options
#endif

} // namespace sph
