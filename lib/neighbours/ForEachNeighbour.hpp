#pragma once
// The gather loop of every pair pass: each particle visits the particles of the cells around
// it within the kernel's support.
#include "core/Inline.hpp"
#include "core/Types.hpp"
#include "neighbours/CellList.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace sph {

/// Candidates of one neighbour range are tested in blocks of this many: the cut-off test is
/// branch-free (the ~30 % that pass are compacted), so no misprediction per candidate.
inline constexpr std::uint32_t kCandidateBlock = 64;

/// Writes the candidates j of [b, e) with 0 < r2 < support2 (i itself has r2 = 0) to
/// index[0..k) and their r2 to dist2[0..k), in index order; returns k.
template <int Dim>
SPH_ALWAYS_INLINE inline std::uint32_t
neighboursAmong(const Vec<Dim>* x, const Vec<Dim>& xi, double support2, std::uint32_t b,
                std::uint32_t e, std::uint32_t* index, double* dist2) {
  std::uint32_t k = 0, j = b;
#if defined(__SSE2__)
  if constexpr (Dim == 2) {
    // Two candidates per step, one per lane; r2 = x^2 + y^2 as squaredNorm adds them.
    const __m128d xi2 = _mm_loadu_pd(xi.data()), cut = _mm_set1_pd(support2);
    for (const double* xj = x[j].data(); j + 1 < e; j += 2, xj += 4) {
      const __m128d d0 = _mm_sub_pd(xi2, _mm_loadu_pd(xj));
      const __m128d d1 = _mm_sub_pd(xi2, _mm_loadu_pd(xj + 2));
      const __m128d s0 = _mm_mul_pd(d0, d0), s1 = _mm_mul_pd(d1, d1);
      const __m128d r2 = _mm_add_pd(_mm_unpacklo_pd(s0, s1), _mm_unpackhi_pd(s0, s1));
      const auto in = static_cast<std::uint32_t>(
          _mm_movemask_pd(_mm_and_pd(_mm_cmplt_pd(r2, cut), _mm_cmpgt_pd(r2, _mm_setzero_pd()))));
      index[k] = j;
      _mm_store_sd(dist2 + k, r2);
      k += in & 1u;
      index[k] = j + 1;
      _mm_storeh_pd(dist2 + k, r2);
      k += in >> 1;
    }
  }
#endif
  for (; j < e; ++j) {
    const double r2 = (xi - x[j]).squaredNorm();
    index[k] = j;
    dist2[k] = r2;
    k += static_cast<std::uint32_t>((r2 < support2) & (r2 > 0.0));
  }
  return k;
}

/// The neighbours gathered before a pair loop runs over them: those of all the rows around a
/// particle at once (about 25 in 2D), so that the loop starts and ends once per particle.
inline constexpr std::uint32_t kNeighbourBuffer = 4 * kCandidateBlock;

/// Calls block(index, dist2, k) for the particles j = index[0..k) of the cells around xi with
/// 0 < r2 = dist2[q] < support2, in the order of forEachNeighbour: once per particle, or more
/// often where more than kNeighbourBuffer - kCandidateBlock neighbours crowd. Mode: the grid's
/// halo known when compiled, or asked (CellList::forEachNeighbourRange).
template <int Dim, HaloMode Mode = HaloMode::Ask, class Block>
SPH_ALWAYS_INLINE inline void forEachNeighbourBlock(const CellList<Dim>& cells, const Vec<Dim>* x,
                                                    const Vec<Dim>& xi, double support2,
                                                    Block&& block) {
  alignas(16) std::uint32_t index[kNeighbourBuffer];
  alignas(16) double dist2[kNeighbourBuffer];
  std::uint32_t k = 0;
  cells.template forEachNeighbourRange<Mode>(
      xi, [&](std::uint32_t begin, std::uint32_t end) SPH_ALWAYS_INLINE {
        for (std::uint32_t b = begin; b < end; b += kCandidateBlock) {
          if (k + kCandidateBlock > kNeighbourBuffer) {
            block(static_cast<const std::uint32_t*>(index), static_cast<const double*>(dist2), k);
            k = 0;
          }
          const std::uint32_t e = std::min(end, b + kCandidateBlock);
          k += neighboursAmong<Dim>(x, xi, support2, b, e, index + k, dist2 + k);
        }
      });
  if (k > 0) block(static_cast<const std::uint32_t*>(index), static_cast<const double*>(dist2), k);
}

/// Calls pair(j, r2) for every particle j of the cells around xi with 0 < r2 < support2;
/// count += their number.
template <int Dim, HaloMode Mode = HaloMode::Ask, class Pair>
SPH_ALWAYS_INLINE inline void forEachNeighbourCounted(const CellList<Dim>& cells, const Vec<Dim>* x,
                                                      const Vec<Dim>& xi, double support2,
                                                      std::size_t& count, Pair&& pair) {
  forEachNeighbourBlock<Dim, Mode>(
      cells, x, xi, support2,
      [&](const std::uint32_t* index, const double* dist2, std::uint32_t k) SPH_ALWAYS_INLINE {
        count += k;
        for (std::uint32_t q = 0; q < k; ++q)
          pair(index[q], dist2[q]);
      });
}

/// Calls pair(j, r2) for every particle j of the cells around xi with 0 < r2 < support2.
template <int Dim, class Pair>
SPH_ALWAYS_INLINE inline void forEachNeighbour(const CellList<Dim>& cells, const Vec<Dim>* x,
                                               const Vec<Dim>& xi, double support2, Pair&& pair) {
  std::size_t count = 0;
  forEachNeighbourCounted<Dim>(cells, x, xi, support2, count, pair);
}

/// The neighbours of forEachNeighbourBlock two at a time, two(j0, j1, r2) with r2[0..2) their
/// r^2, where both(j) holds for consecutive ones, and one by one otherwise, one(j, r2), in the
/// order of the neighbours (the two-wide pair loops, physics/*TwoWide.hpp); count += their
/// number.
template <int Dim, HaloMode Mode = HaloMode::Ask, class Both, class Two, class One>
SPH_ALWAYS_INLINE inline void
forEachNeighbourTwoAtATime(const CellList<Dim>& cells, const Vec<Dim>* x, const Vec<Dim>& xi,
                           double support2, std::size_t& count, Both&& both, Two&& two, One&& one) {
  forEachNeighbourBlock<Dim, Mode>(
      cells, x, xi, support2,
      [&](const std::uint32_t* index, const double* dist2, std::uint32_t k) SPH_ALWAYS_INLINE {
        count += k;
        std::uint32_t q = 0;
        while (q + 1 < k) {
          // A run of two-wide pairs as a loop of its own, without the one-by-one path's
          // branch in it (fewer instructions a pair: README.md, Benchmark).
          while (q + 1 < k && both(index[q]) && both(index[q + 1])) {
            two(index[q], index[q + 1], dist2 + q);
            q += 2;
          }
          if (q + 1 < k) {
            one(index[q], dist2[q]);
            ++q;
          }
        }
        if (q < k) one(index[q], dist2[q]);
      });
}

} // namespace sph
