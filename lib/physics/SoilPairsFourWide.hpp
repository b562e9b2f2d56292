#pragma once
// Four soil-soil pairs of one soil particle at once, one per AVX2 lane (2D): the terms of
// physics/SoilPairsTwoWide.hpp operation for operation (eq. 1 continuity, the stress sums of
// eq. 2, the velocity gradient and Monaghan's artificial viscosity), so the same bits as the
// two-wide and the pair-by-pair loops of the soil pass (physics/SoilMomentumBui2008.hpp): no
// FMA, division and square root correctly rounded in every width, the approaching test a lane
// mask, and the lanes' terms added to the sums one pair after the other, in the order of the
// neighbours. Pairs with an artificial stress term, walls and water stay pair by pair.
//
// Compiled for AVX2 by GCC's target pragma, as the water's four-wide pairs: the soil pass calls
// soilPairsFourWide once per soil particle where pairsFourWideChosen() says the CPU has AVX2
// (physics/PairsFourWideChoice.hpp), and it gathers the neighbours
// (neighbours/ForEachNeighbourFourWide.hpp) and sums the pairs (neighbours/PairRunsFourWide.hpp).
#include "core/Inline.hpp"
#include "core/Types.hpp"
#include "kernels/KernelFourWide.hpp"
#include "neighbours/ForEachNeighbourFourWide.hpp"
#include "neighbours/PairRunsFourWide.hpp"
#include "physics/PairsFourWideChoice.hpp"
#include "physics/SoilPairsTwoWide.hpp"

#include <cstddef>
#include <cstdint>

#if defined(SPH_PAIRS_FOUR_WIDE) && defined(SPH_SOIL_PAIRS_TWO_WIDE)
#define SPH_SOIL_PAIRS_FOUR_WIDE 1
#endif

namespace sph {

/// What the soil pairs of one soil particle i share: its state and its phase's viscosity, as
/// scalars (the four-wide code broadcasts them), and the per-particle volumes V_j = m_j / rho_j
/// (PairFactors).
struct SoilPairsFourWideInputs {
  const Vec<2>* x;
  const Vec<2>* v;
  const double *density, *mass, *volume;
  const SymTensor* stress;
  Vec<2> xi, vi;
  double rhoi, eta2, h, minusAlphaC0, beta;
};

#if defined(SPH_SOIL_PAIRS_FOUR_WIDE)
#pragma GCC push_options
#pragma GCC target("avx2")

/// Adds the pairs (i, index[q]) for q in [0, k), plain soil (plainSoil(j): soil without an
/// artificial stress term) or not (one(j, r2) adds those, pair by pair, to sumsOut),
/// 0 < dist2[q] < (2h)^2, to the sums of i, in the order of q.
template <class Kernel, class PlainSoil, class One>
SPH_ALWAYS_INLINE inline void
soilPairsFourWideBlock(const SoilPairsFourWideInputs& s, const KernelFourWide<Kernel>& w,
                       const std::uint32_t* index, const double* dist2, std::uint32_t k,
                       PlainSoil&& plainSoil, One&& one, SoilPairSums& sumsOut) {
  // The sums in registers, not behind the reference (which one() writes too): out before
  // one(), back in after it.
  SoilPairSums sums = sumsOut;
  const __m256d xi = _mm256_set1_pd(s.xi[0]), yi = _mm256_set1_pd(s.xi[1]);
  const __m256d vxi = _mm256_set1_pd(s.vi[0]), vyi = _mm256_set1_pd(s.vi[1]);
  const __m256d rhoi = _mm256_set1_pd(s.rhoi), eta2 = _mm256_set1_pd(s.eta2);
  const __m256d h = _mm256_set1_pd(s.h), minusAlphaC0 = _mm256_set1_pd(s.minusAlphaC0);
  const __m256d beta = _mm256_set1_pd(s.beta);

  const auto pairByPair = [&](std::uint32_t j, double r2) SPH_ALWAYS_INLINE {
    sumsOut = sums;
    one(j, r2);
    sums = sumsOut;
  };
  const auto four = [&](const std::uint32_t* j, __m256d r2, std::uint32_t lanes) SPH_ALWAYS_INLINE {
    __m256d xj, yj, vxj, vyj;
    gatherFourXY<2>(s.x, j, xj, yj);
    gatherFourXY<2>(s.v, j, vxj, vyj);
    const __m256d rx = _mm256_sub_pd(xi, xj), ry = _mm256_sub_pd(yi, yj);
    const __m256d vx = _mm256_sub_pd(vxi, vxj), vy = _mm256_sub_pd(vyi, vyj);

    const __m256d F = w.F(r2);

    const __m256d rhoj = gatherFour(s.density, j), mj = gatherFour(s.mass, j);
    const __m256d vr = _mm256_add_pd(_mm256_mul_pd(vx, rx), _mm256_mul_pd(vy, ry));
    // eq. 1: continuity
    const __m256d continuity = _mm256_mul_pd(_mm256_mul_pd(mj, F), vr);

    // V_j grad W and the stress of j (eq. 2), the velocity gradient's V_j v_j (x) grad W
    const __m256d gScale = _mm256_mul_pd(gatherFour(s.volume, j), F);
    const __m256d gx = _mm256_mul_pd(gScale, rx), gy = _mm256_mul_pd(gScale, ry);
    const auto stress = [&](int c) SPH_ALWAYS_INLINE {
      return _mm256_set_pd(s.stress[j[3]].c[c], s.stress[j[2]].c[c], s.stress[j[1]].c[c],
                           s.stress[j[0]].c[c]);
    };
    const __m256d sxx = stress(SymTensor::XX), syy = stress(SymTensor::YY);
    const __m256d sxy = stress(SymTensor::XY);
    const __m256d sgx = _mm256_add_pd(_mm256_mul_pd(sxx, gx), _mm256_mul_pd(sxy, gy));
    const __m256d sgy = _mm256_add_pd(_mm256_mul_pd(sxy, gx), _mm256_mul_pd(syy, gy));

    // Monaghan's viscosity as artificialViscosityMonaghan1992Pair has it, 0 where receding
    const __m256d r2Eta2 = _mm256_add_pd(r2, eta2), rhoSum = _mm256_add_pd(rhoi, rhoj);
    const __m256d approaching = _mm256_cmp_pd(vr, _mm256_setzero_pd(), _CMP_LT_OQ);
    const __m256d inv = _mm256_div_pd(_mm256_set1_pd(1.0), _mm256_mul_pd(r2Eta2, rhoSum));
    const __m256d mu = _mm256_mul_pd(_mm256_mul_pd(h, vr), _mm256_mul_pd(inv, rhoSum));
    const __m256d viscous = _mm256_mul_pd(
        _mm256_add_pd(_mm256_mul_pd(minusAlphaC0, mu), _mm256_mul_pd(_mm256_mul_pd(beta, mu), mu)),
        _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(2.0), inv), r2Eta2));
    const __m256d sc = _mm256_mul_pd(_mm256_mul_pd(mj, _mm256_and_pd(approaching, viscous)), F);
    const __m256d fx = _mm256_mul_pd(sc, rx), fy = _mm256_mul_pd(sc, ry);

    // Per pair, as the pair-by-pair loop; v_j of pair l is (vxj, vyj)'s lane l.
    const auto add = [&](std::uint32_t l) SPH_ALWAYS_INLINE {
      sums.drho += laneOf(continuity, l);
      const __m128d vj = laneXY(vxj, vyj, l);
      sums.sumGV = _mm_add_pd(sums.sumGV, laneXY(gx, gy, l));
      sums.sigmaGV = _mm_add_pd(sums.sigmaGV, laneXY(sgx, sgy, l));
      sums.vGVx = _mm_add_pd(sums.vGVx, _mm_mul_pd(vj, laneXY(gx, gx, l)));
      sums.vGVy = _mm_add_pd(sums.vGVy, _mm_mul_pd(vj, laneXY(gy, gy, l)));
      sums.a = _mm_sub_pd(sums.a, laneXY(fx, fy, l));
    };
    forEachLane(lanes, add);
  };
  forEachRunOfFour(index, dist2, k, plainSoil, pairByPair, four);
  sumsOut = sums;
}

/// The pairs of soil particle i with its neighbours in the cell ranges [range[2q],
/// range[2q + 1]) (neighbourRangesAround), q < n/2, as soilPairsFourWideBlock adds them;
/// returns their number. The one call from the portable build into the AVX2 code per particle.
template <class Kernel, class PlainSoil, class One>
[[gnu::noinline]] std::size_t
soilPairsFourWide(const SoilPairsFourWideInputs& s, const Kernel& kernel, double support2,
                  const std::uint32_t* range, int n, PlainSoil&& plainSoil, One&& one,
                  SoilPairSums& sums) {
  const KernelFourWide<Kernel> w(kernel);
  std::size_t count = 0;
  forEachNeighbourBlockFourWide<2>(
      s.x, s.xi, support2, range, n,
      [&](const std::uint32_t* index, const double* dist2, std::uint32_t k) SPH_ALWAYS_INLINE {
        count += k;
        soilPairsFourWideBlock(s, w, index, dist2, k, plainSoil, one, sums);
      });
  return count;
}

#pragma GCC pop_options
#endif

} // namespace sph
