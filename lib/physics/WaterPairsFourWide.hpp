#pragma once
// Four water-water pairs of one material at once, one per AVX2 lane (2D and 3D): the terms of
// physics/WaterPairsTwoWide.hpp, operation for operation (eq. 1 continuity, eq. 2 pressure,
// Monaghan's artificial and Lo & Shao's laminar viscosity, Fourtakas' density diffusion), so
// the same bits as the two-wide and the pair-by-pair loops: no FMA (AVX2 has none), sqrt and
// division correctly rounded in every width, and the lanes' terms added to the sums one pair
// after the other, in the order of the neighbours.
//
// The code is compiled for AVX2 by GCC's target pragma, the rest of the build staying portable
// x86-64: the pass (physics/WaterContinuityMomentum.hpp) calls waterPairsFourWide once per
// particle where pairsFourWideChosen() says the CPU has AVX2 (physics/PairsFourWideChoice.hpp),
// and it gathers the neighbours (neighbours/ForEachNeighbourFourWide.hpp) and sums the pairs
// (neighbours/PairRunsFourWide.hpp: the runs, the gathers and the lanes taken out in order). A
// function of the portable build cannot inline AVX2 code, hence the call.
#include "core/Inline.hpp"
#include "core/Types.hpp"
#include "kernels/KernelFourWide.hpp"
#include "neighbours/ForEachNeighbourFourWide.hpp"
#include "neighbours/PairRunsFourWide.hpp"
#include "physics/PairsFourWideChoice.hpp"

#include <cstddef>
#include <cstdint>

#if defined(SPH_PAIRS_FOUR_WIDE)
#define SPH_WATER_PAIRS_FOUR_WIDE 1
#endif

namespace sph {

/// What the pairs of one water particle i share: its state and its phase's constants, as
/// scalars (the four-wide code broadcasts them), and the per-particle factors (PairFactors).
template <int Dim>
struct WaterPairsFourWideInputs {
  const Vec<Dim>* x;
  const Vec<Dim>* v;
  const double *density, *mass, *pOverRho2, *volume;
  Vec<Dim> xi, vi, g;
  double rhoi, pOverRho2i, eta2, h, minusAlphaC0, beta, nu, rho0OverC02, deltaHc0;
  bool diffusive, laminar;
};

#if defined(SPH_WATER_PAIRS_FOUR_WIDE)
#pragma GCC push_options
#pragma GCC target("avx2")

/// Adds the pairs (i, index[q]) for q in [0, k), all water of i's material (sameWater) or not
/// (one(j, r2) adds those, pair by pair), 0 < dist2[q] < (2h)^2, to the sums of i: a (x, y), az
/// (3D: z), drho (eq. 1) and the density diffusion, in the order of q. A run of water pairs goes
/// four at a time, its last lanes unused where fewer than four are left. A 3D dot product adds
/// (x + y) + z, as Eigen's does.
template <int Dim, class Kernel, class SameWater, class One>
SPH_ALWAYS_INLINE inline void
waterPairsFourWideBlock(const WaterPairsFourWideInputs<Dim>& s, const KernelFourWide<Kernel>& w,
                        const std::uint32_t* index, const double* dist2, std::uint32_t k,
                        SameWater&& sameWater, One&& one, __m128d& aSum, double& azSum,
                        double& drhoSum, double& diffusionSum) {
  static_assert(Dim == 2 || Dim == 3);
  // The sums in registers, not behind the references (which one() writes too): out before
  // one(), back in after it.
  __m128d a = aSum;
  double az = azSum, drho = drhoSum, diffusion = diffusionSum;
  const auto out = [&]() SPH_ALWAYS_INLINE {
    aSum = a;
    azSum = az;
    drhoSum = drho;
    diffusionSum = diffusion;
  };
  const __m256d one4 = _mm256_set1_pd(1.0);
  const __m256d xi = _mm256_set1_pd(s.xi[0]), yi = _mm256_set1_pd(s.xi[1]);
  const __m256d vxi = _mm256_set1_pd(s.vi[0]), vyi = _mm256_set1_pd(s.vi[1]);
  const __m256d zi = _mm256_set1_pd(s.xi[Dim - 1]), vzi = _mm256_set1_pd(s.vi[Dim - 1]);
  const __m256d rhoi = _mm256_set1_pd(s.rhoi), pOverRho2i = _mm256_set1_pd(s.pOverRho2i);
  const __m256d eta2 = _mm256_set1_pd(s.eta2), h = _mm256_set1_pd(s.h);
  const __m256d minusAlphaC0 = _mm256_set1_pd(s.minusAlphaC0), beta = _mm256_set1_pd(s.beta);
  const __m256d nu = _mm256_set1_pd(s.nu);
  const __m256d gx = _mm256_set1_pd(s.g[0]), gy = _mm256_set1_pd(s.g[1]);
  const __m256d gz = _mm256_set1_pd(s.g[Dim - 1]);
  const __m256d rho0OverC02 = _mm256_set1_pd(s.rho0OverC02);
  const __m256d deltaHc0 = _mm256_set1_pd(s.deltaHc0);

  const auto pairByPair = [&](std::uint32_t j, double r2) SPH_ALWAYS_INLINE {
    out();
    one(j, r2);
    a = aSum;
    az = azSum;
    drho = drhoSum;
    diffusion = diffusionSum;
  };
  const auto four = [&](const std::uint32_t* j, __m256d r2, std::uint32_t lanes) SPH_ALWAYS_INLINE {
    __m256d xj, yj, vxj, vyj;
    gatherFourXY<Dim>(s.x, j, xj, yj);
    gatherFourXY<Dim>(s.v, j, vxj, vyj);
    const __m256d rx = _mm256_sub_pd(xi, xj), ry = _mm256_sub_pd(yi, yj);
    const __m256d vx = _mm256_sub_pd(vxi, vxj), vy = _mm256_sub_pd(vyi, vyj);
    __m256d rz = _mm256_setzero_pd(), vz = _mm256_setzero_pd();
    if constexpr (Dim == 3) {
      rz = _mm256_sub_pd(zi, gatherFourZ(s.x, j));
      vz = _mm256_sub_pd(vzi, gatherFourZ(s.v, j));
    }

    const __m256d F = w.F(r2);

    const __m256d rhoj = gatherFour(s.density, j), mj = gatherFour(s.mass, j);
    __m256d vr = _mm256_add_pd(_mm256_mul_pd(vx, rx), _mm256_mul_pd(vy, ry));
    if constexpr (Dim == 3) vr = _mm256_add_pd(vr, _mm256_mul_pd(vz, rz));
    const __m256d r2Eta2 = _mm256_add_pd(r2, eta2), rhoSum = _mm256_add_pd(rhoi, rhoj);
    // eq. 1: continuity
    const __m256d continuity = _mm256_mul_pd(_mm256_mul_pd(mj, vr), F);
    // eq. 2: -(p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij), one division a pair as in the two-wide loop
    __m256d coeff = _mm256_add_pd(pOverRho2i, gatherFour(s.pOverRho2, j));
    const __m256d approaching = _mm256_cmp_pd(vr, _mm256_setzero_pd(), _CMP_LT_OQ);
    const __m256d rhoSumOrOne = selectFourLanes(approaching, rhoSum, one4);
    const __m256d inv = _mm256_div_pd(one4, _mm256_mul_pd(r2Eta2, rhoSumOrOne));
    const __m256d invR2Eta2 = _mm256_mul_pd(inv, rhoSumOrOne);
    const __m256d mu = _mm256_mul_pd(_mm256_mul_pd(h, vr), invR2Eta2);
    const __m256d viscous = _mm256_mul_pd(
        _mm256_add_pd(_mm256_mul_pd(minusAlphaC0, mu), _mm256_mul_pd(_mm256_mul_pd(beta, mu), mu)),
        _mm256_mul_pd(_mm256_mul_pd(_mm256_set1_pd(2.0), inv), r2Eta2));
    coeff = _mm256_add_pd(coeff, _mm256_and_pd(approaching, viscous)); // + 0 receding: exact
    const __m256d sc = _mm256_mul_pd(_mm256_mul_pd(mj, coeff), F);

    const __m256d fx = _mm256_mul_pd(sc, rx), fy = _mm256_mul_pd(sc, ry);
    const __m256d fz = _mm256_mul_pd(sc, rz); // 3D
    __m256d lam = _mm256_setzero_pd(), lamVx = lam, lamVy = lam, lamVz = lam, term = lam;
    if (s.laminar) {
      // LaminarViscosityLoShao2002.hpp: m_j 4 nu r^2 F / ((r^2 + eta^2) rho_sum) v_ij
      lam = _mm256_div_pd(
          _mm256_mul_pd(
              _mm256_mul_pd(
                  _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(mj, _mm256_set1_pd(4.0)), nu), r2), F),
              invR2Eta2),
          rhoSum);
      lamVx = _mm256_mul_pd(lam, vx);
      lamVy = _mm256_mul_pd(lam, vy);
      lamVz = _mm256_mul_pd(lam, vz);
    }
    if (s.diffusive) {
      // DensityDiffusionFourtakas2019.hpp with g.(x_j - x_i) = -g.x_ij
      __m256d gDotX = _mm256_add_pd(_mm256_mul_pd(gx, rx), _mm256_mul_pd(gy, ry));
      if constexpr (Dim == 3) gDotX = _mm256_add_pd(gDotX, _mm256_mul_pd(gz, rz));
      const __m256d gDotXji = _mm256_xor_pd(_mm256_set1_pd(-0.0), gDotX); // sign flip: exact
      const __m256d psi =
          _mm256_mul_pd(_mm256_set1_pd(2.0), _mm256_add_pd(_mm256_sub_pd(rhoi, rhoj),
                                                           _mm256_mul_pd(rho0OverC02, gDotXji)));
      term = _mm256_mul_pd(
          _mm256_mul_pd(
              _mm256_mul_pd(_mm256_mul_pd(_mm256_mul_pd(deltaHc0, gatherFour(s.volume, j)), psi),
                            F),
              r2),
          invR2Eta2);
    }
    // Per pair, as the pair-by-pair loop: the laminar term before the pressure term.
    const auto add = [&](std::uint32_t l) SPH_ALWAYS_INLINE {
      drho += laneOf(continuity, l);
      if (s.laminar) {
        a = _mm_add_pd(a, laneXY(lamVx, lamVy, l));
        if constexpr (Dim == 3) az += laneOf(lamVz, l);
      }
      a = _mm_sub_pd(a, laneXY(fx, fy, l));
      if constexpr (Dim == 3) az -= laneOf(fz, l);
      if (s.diffusive) diffusion += laneOf(term, l);
    };
    forEachLane(lanes, add);
  };
  forEachRunOfFour(index, dist2, k, sameWater, pairByPair, four);
  out();
}

/// The pairs of particle i with its neighbours in the cell ranges [range[2q], range[2q + 1])
/// (CellList::forEachNeighbourRange), q < n/2, as waterPairsFourWideBlock adds them; returns
/// their number. The one call from the portable build into the AVX2 code per particle.
template <int Dim, class Kernel, class SameWater, class One>
[[gnu::noinline]] std::size_t
waterPairsFourWide(const WaterPairsFourWideInputs<Dim>& s, const Kernel& kernel, double support2,
                   const std::uint32_t* range, int n, SameWater&& sameWater, One&& one, __m128d& a,
                   double& az, double& drho, double& diffusion) {
  const KernelFourWide<Kernel> w(kernel);
  std::size_t count = 0;
  forEachNeighbourBlockFourWide<Dim>(
      s.x, s.xi, support2, range, n,
      [&](const std::uint32_t* index, const double* dist2, std::uint32_t k) SPH_ALWAYS_INLINE {
        count += k;
        waterPairsFourWideBlock(s, w, index, dist2, k, sameWater, one, a, az, drho, diffusion);
      });
  return count;
}

#pragma GCC pop_options
#endif

} // namespace sph
