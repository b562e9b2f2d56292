#pragma once
// Two soil-soil pairs of one soil particle at once, one per SSE2 lane: the terms of the soil
// pass (SoilMomentumBui2008.hpp: eq. 1 continuity, the stress sums of eq. 2, the velocity
// gradient and Monaghan's artificial viscosity) in the same order of operations, and no branch
// per pair: the approaching test of the artificial viscosity, a coin toss per pair, is a lane
// mask, and so are the kernel's branches (kernels/KernelTwoWide.hpp). The lanes' terms are
// added to the sums one pair after the other, in the order of the neighbours, so that the sums
// keep the bits of the pair-by-pair loop. Pairs with an artificial stress term stay pair by
// pair.
#include "core/Inline.hpp"
#include "core/Types.hpp"
#include "kernels/KernelTwoWide.hpp"
#include "physics/WaterPairsTwoWide.hpp"

#include <cstdint>

#if defined(SPH_KERNEL_TWO_WIDE)
#define SPH_SOIL_PAIRS_TWO_WIDE 1
#endif

namespace sph {

#if defined(SPH_SOIL_PAIRS_TWO_WIDE)

/// What the soil pairs of one soil particle i share: its state, its phase's viscosity, the
/// per-particle volumes V_j = m_j / rho_j (PairFactors) and the kernel's two-wide gradient.
template <class Kernel>
struct SoilPairsTwoWideInputs {
  const Vec<2>* x;
  const Vec<2>* v;
  const double *density, *mass, *volume;
  const SymTensor* stress;
  __m128d xi, vi; // (x, y) of particle i
  __m128d rhoi;   // broadcast
  __m128d eta2, h, minusAlphaC0, beta;
  KernelTwoWide<Kernel> kernel;
};

/// The sums of one soil particle that its soil pairs add to (SoilMomentumBui2008.hpp), local
/// values for the particle's whole neighbour loop, stored once at its end (the compiler keeps
/// in SSE2's 16 registers what fits beside the pass's constants and spills the rest). The
/// pair-by-pair path receives them in its Eigen form and gives them back (store and load are
/// exact: the same bits).
struct SoilPairSums {
  __m128d a;       // artificial viscosity
  double drho;     // eq. 1
  __m128d sumGV;   // sum_j V_j grad W
  __m128d sigmaGV; // sum_j V_j sigma_j . grad W
  __m128d vGVx;    // sum_j V_j v_j (x) grad W, its column of grad_x W
  __m128d vGVy;    // and of grad_y W

  SPH_ALWAYS_INLINE static SoilPairSums load(const Vec<2>& a, double drho, const Vec<2>& sumGV,
                                             const Vec<2>& sigmaGV, const Eigen::Matrix2d& vGV) {
    return SoilPairSums{_mm_loadu_pd(a.data()),     drho,
                        _mm_loadu_pd(sumGV.data()), _mm_loadu_pd(sigmaGV.data()),
                        _mm_loadu_pd(vGV.data()),   _mm_loadu_pd(vGV.data() + 2)};
  }

  SPH_ALWAYS_INLINE void store(Vec<2>& aOut, double& drhoOut, Vec<2>& sumGVOut, Vec<2>& sigmaGVOut,
                               Eigen::Matrix2d& vGVOut) const {
    _mm_storeu_pd(aOut.data(), a);
    drhoOut = drho;
    _mm_storeu_pd(sumGVOut.data(), sumGV);
    _mm_storeu_pd(sigmaGVOut.data(), sigmaGV);
    _mm_storeu_pd(vGVOut.data(), vGVx);
    _mm_storeu_pd(vGVOut.data() + 2, vGVy);
  }
};

/// Adds the soil pairs (i, j0) and (i, j1), 0 < r2 < (2h)^2 each, to the sums of i, j0's
/// terms first.
template <class Kernel>
SPH_ALWAYS_INLINE inline void soilPairsTwoWide(const SoilPairsTwoWideInputs<Kernel>& c,
                                               std::uint32_t j0, std::uint32_t j1, __m128d r2,
                                               SoilPairSums& sums) {
  const __m128d r0 = _mm_sub_pd(c.xi, _mm_loadu_pd(c.x[j0].data()));
  const __m128d r1 = _mm_sub_pd(c.xi, _mm_loadu_pd(c.x[j1].data()));
  const __m128d rx = _mm_unpacklo_pd(r0, r1), ry = _mm_unpackhi_pd(r0, r1);
  const __m128d vj0 = _mm_loadu_pd(c.v[j0].data()), vj1 = _mm_loadu_pd(c.v[j1].data());
  const __m128d v0 = _mm_sub_pd(c.vi, vj0), v1 = _mm_sub_pd(c.vi, vj1);
  const __m128d vx = _mm_unpacklo_pd(v0, v1), vy = _mm_unpackhi_pd(v0, v1);

  const __m128d F = c.kernel.F(r2);

  const __m128d rhoj = gatherTwo(c.density, j0, j1), mj = gatherTwo(c.mass, j0, j1);
  const __m128d vr = _mm_add_pd(_mm_mul_pd(vx, rx), _mm_mul_pd(vy, ry));
  // eq. 1: continuity
  const __m128d continuity = _mm_mul_pd(_mm_mul_pd(mj, F), vr);
  sums.drho += _mm_cvtsd_f64(continuity);
  sums.drho += _mm_cvtsd_f64(_mm_unpackhi_pd(continuity, continuity));

  // V_j grad W and the stress of j (eq. 2), the velocity gradient's V_j v_j (x) grad W
  const __m128d gScale = _mm_mul_pd(gatherTwo(c.volume, j0, j1), F);
  const __m128d gx = _mm_mul_pd(gScale, rx), gy = _mm_mul_pd(gScale, ry);
  const double* s0 = c.stress[j0].c.data();
  const double* s1 = c.stress[j1].c.data();
  const __m128d sxx = _mm_loadh_pd(_mm_load_sd(s0 + SymTensor::XX), s1 + SymTensor::XX);
  const __m128d syy = _mm_loadh_pd(_mm_load_sd(s0 + SymTensor::YY), s1 + SymTensor::YY);
  const __m128d sxy = _mm_loadh_pd(_mm_load_sd(s0 + SymTensor::XY), s1 + SymTensor::XY);
  const __m128d sgx = _mm_add_pd(_mm_mul_pd(sxx, gx), _mm_mul_pd(sxy, gy));
  const __m128d sgy = _mm_add_pd(_mm_mul_pd(sxy, gx), _mm_mul_pd(syy, gy));

  // Monaghan's viscosity as artificialViscosityMonaghan1992Pair has it, 0 where receding
  const __m128d r2Eta2 = _mm_add_pd(r2, c.eta2), rhoSum = _mm_add_pd(c.rhoi, rhoj);
  const __m128d approaching = _mm_cmplt_pd(vr, _mm_setzero_pd());
  const __m128d inv = _mm_div_pd(_mm_set1_pd(1.0), _mm_mul_pd(r2Eta2, rhoSum));
  const __m128d mu = _mm_mul_pd(_mm_mul_pd(c.h, vr), _mm_mul_pd(inv, rhoSum));
  const __m128d viscous =
      _mm_mul_pd(_mm_add_pd(_mm_mul_pd(c.minusAlphaC0, mu), _mm_mul_pd(_mm_mul_pd(c.beta, mu), mu)),
                 _mm_mul_pd(_mm_mul_pd(_mm_set1_pd(2.0), inv), r2Eta2));
  const __m128d s = _mm_mul_pd(_mm_mul_pd(mj, _mm_and_pd(approaching, viscous)), F);
  const __m128d fx = _mm_mul_pd(s, rx), fy = _mm_mul_pd(s, ry);

  // j0's terms, then j1's: (x, y) of a lane is unpacklo (lane 0) or unpackhi (lane 1)
  sums.sumGV = _mm_add_pd(sums.sumGV, _mm_unpacklo_pd(gx, gy));
  sums.sigmaGV = _mm_add_pd(sums.sigmaGV, _mm_unpacklo_pd(sgx, sgy));
  sums.vGVx = _mm_add_pd(sums.vGVx, _mm_mul_pd(vj0, _mm_unpacklo_pd(gx, gx)));
  sums.vGVy = _mm_add_pd(sums.vGVy, _mm_mul_pd(vj0, _mm_unpacklo_pd(gy, gy)));
  sums.a = _mm_sub_pd(sums.a, _mm_unpacklo_pd(fx, fy));
  sums.sumGV = _mm_add_pd(sums.sumGV, _mm_unpackhi_pd(gx, gy));
  sums.sigmaGV = _mm_add_pd(sums.sigmaGV, _mm_unpackhi_pd(sgx, sgy));
  sums.vGVx = _mm_add_pd(sums.vGVx, _mm_mul_pd(vj1, _mm_unpackhi_pd(gx, gx)));
  sums.vGVy = _mm_add_pd(sums.vGVy, _mm_mul_pd(vj1, _mm_unpackhi_pd(gy, gy)));
  sums.a = _mm_sub_pd(sums.a, _mm_unpackhi_pd(fx, fy));
}

#endif

} // namespace sph
