#pragma once
// The gather loop of every pair pass: each particle visits the particles of the cells around
// it within the kernel's support.
#include "core/Inline.hpp"
#include "core/Types.hpp"
#include "neighbours/CellList.hpp"

#include <algorithm>
#include <cstdint>

namespace sph {

/// Candidates of one neighbour range are tested in blocks of this many: the cut-off test is
/// branch-free (the ~30 % that pass are compacted), so no misprediction per candidate.
inline constexpr std::uint32_t kCandidateBlock = 64;

/// Calls pair(j, r2) for every particle j of the cells around xi with 0 < r2 < support2.
template <int Dim, class Pair>
SPH_ALWAYS_INLINE inline void forEachNeighbour(const CellList<Dim>& cells, const Vec<Dim>* x,
                                               const Vec<Dim>& xi, double support2, Pair&& pair) {
  cells.forEachNeighbourRange(xi, [&](std::uint32_t begin, std::uint32_t end) SPH_ALWAYS_INLINE {
    std::uint32_t index[kCandidateBlock];
    double dist2[kCandidateBlock];
    for (std::uint32_t b = begin; b < end; b += kCandidateBlock) {
      const std::uint32_t e = std::min(end, b + kCandidateBlock);
      std::uint32_t k = 0;
      for (std::uint32_t j = b; j < e; ++j) {
        const double r2 = (xi - x[j]).squaredNorm();
        index[k] = j;
        dist2[k] = r2;
        k += static_cast<std::uint32_t>((r2 < support2) & (r2 > 0.0)); // i itself has r2 = 0
      }
      for (std::uint32_t q = 0; q < k; ++q)
        pair(index[q], dist2[q]);
    }
  });
}

} // namespace sph
