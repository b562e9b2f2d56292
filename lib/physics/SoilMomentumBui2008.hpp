#pragma once
// The neighbour pass of paper eqs. 1-2 for soil particles (Bui et al. 2008): density rate,
// acceleration from the full stress tensor with artificial viscosity and the artificial
// stress of Gray, Monaghan & Swift (2001), and the velocity gradient that drives eq. 9.
//   Dv_i/Dt = sum_j m_j [ (sigma_i + sigma_j)/(rho_i rho_j) - Pi_ij I + F_ij^n (R_i + R_j) ]
//             . grad_i W_ij + g,           F_ij = W(r_ij) / W(dp)
//   grad v_i = sum_j (m_j / rho_j) (v_j - v_i) (x) grad_i W_ij
// Water neighbours act through the liquid's pair term (paper section 2.3): the soil particle
// is water of the pressure and density extrapolated to it (SoilWaterInterface.hpp), and takes
// the opposite of the force the water particle takes, so that the pair conserves momentum.
// A porous soil's water acts through its buoyancy and drag instead (PorousFlowBuiNguyen2017.hpp).
// A wall enters the velocity gradient with Adami's ghost velocity on a no-slip patch, with the
// soil particle's own tangential velocity on a friction bed (the wall constrains the normal
// velocity only; the bed's shear is the friction's), with its own velocity on a frictionless
// free-slip patch, which carries the soil's extrapolated shear (a column at rest between such
// walls drifts without it: tests/solver/SoilColumnTest.cpp). A soil particle closer than r0 < dp
// to wall particles loses its velocity towards them (walls/WallNoPenetration.hpp): nothing
// else stops soil at the yield cone's apex.
#include "core/Inline.hpp"
#include "materials/Spin.hpp"
#include "neighbours/ForEachNeighbour.hpp"
#include "physics/ArtificialStressGray2001.hpp"
#include "physics/ArtificialViscosityMonaghan1992.hpp"
#include "physics/LaminarViscosityLoShao2002.hpp"
#include "physics/Pairs.hpp"
#include "physics/SoilPairsFourWide.hpp"
#include "physics/SoilPairsTwoWide.hpp"
#include "walls/BedFrictionCoulomb.hpp"
#include "walls/WallNoPenetration.hpp"

#include <cmath>
#include <vector>

namespace sph {

/// accel and densityRate per particle, the others by soil rank (neighbours/RoleIndex.hpp).
template <int Dim>
struct SoilRateOutputs {
  std::vector<Vec<Dim>>* accel;
  std::vector<double>* densityRate;
  std::vector<SymTensor>* strainRate;
  std::vector<Spin>* spin;
  // Soil sub-cycling (time/SoilSubCycling.hpp): the water pairs' share of accel and densityRate,
  // also written apart here; or null.
  std::vector<Vec<Dim>>* couplingAccel = nullptr;
  std::vector<double>* couplingDensityRate = nullptr;
  // A sub-step's evaluation: the water pairs are left out (their share is held), and only
  // the soil list's owned particles are visited (ownedSoilOnly; else every particle, the soil's
  // taken).
  bool withoutWater = false;
  bool ownedSoilOnly = false;
};

/// The soil pass. `factors` are the water pass's per-particle factors of this evaluation
/// (effective mass, volume V_j = m_j / rho_j, p / rho^2). With them the stress term is summed
/// as (1/rho_i) [sigma_i . sum_j V_j grad W + sum_j V_j sigma_j . grad W], and the velocity
/// gradient as sum_j V_j v_j (x) grad W - v_i (x) sum_j V_j grad W: a pair loads only the
/// in-plane stress of j and costs no division.
template <int Dim, HaloMode Mode, class Kernel, PairLanes Lanes>
RateStats soilMomentumBui2008On(const Kernel& kernel, const RateInputs<Dim>& in,
                                const PairFactors& factors, const ArtificialStressField& stressR,
                                double dp, const SoilRateOutputs<Dim>& out) {
  using VecD = Vec<Dim>;
  using MatD = Eigen::Matrix<double, Dim, Dim>;
  const ParticleSet<Dim>& p = *in.p;
  const PhaseTable& phases = *in.phases;
  const VecD* x = p.position.data();
  const VecD* v = p.velocity.data();
  const double* rho = p.density.data();
  const SymTensor* sigma = p.stress.data();
  // The artificial stress, the water at soil and the outputs but accel and densityRate, by
  // soil rank.
  const std::uint32_t* rank = in.soilList->rank.data();
  const SymTensor* R = stressR.R.data();
  const std::uint8_t* tensile = stressR.tensile.data();
  const bool anyTensile = stressR.count > 0;
  const double* rhoSeen = factors.density.data();
  const double* mEff = factors.mass.data(); // water neighbours
  const double* vol = factors.volume.data();
  const double* pRho2 = factors.pOverRho2.data();
  const Role* role = p.role.data();
  const std::uint16_t* mat = p.material.data();
  const VecD* vWall = in.wallViscousVelocity->data(); // by wall rank
  const VecD* normal = in.bedNormal->data();
  const std::uint32_t* wallRank = in.wallList->rank.data();
  const double* pore = in.waterAtSoil ? in.waterAtSoil->pressure.data() : nullptr;
  const double h = in.h, support2 = kernel.support() * kernel.support();
  const double eta2 = 0.01 * h * h;
  const double invWdp = 1.0 / kernel.W(dp);
  const std::uint32_t* only = out.ownedSoilOnly ? in.soilList->particle.data() : nullptr;
  const std::size_t n = only ? in.soilList->owned : p.owned;
  const bool split = out.couplingAccel != nullptr, withoutWater = out.withoutWater;

  double maxAccel = 0.0, maxSignal = 0.0, maxSpeed = 0.0;
  std::size_t interactions = 0;
  // Lanes: Four and Two are compiled apart (soilMomentumBui2008 picks one), so that each keeps
  // its own registers; a width the build or the kernel lacks falls back to the next narrower one.
#if defined(SPH_SOIL_PAIRS_FOUR_WIDE)
  constexpr bool fourWide =
      Lanes == PairLanes::Four && Dim == 2 && KernelFourWide<Kernel>::available;
#else
  constexpr bool fourWide = false;
#endif
  constexpr bool twoWide = Lanes != PairLanes::One && !fourWide && Dim == 2;

#pragma omp parallel for schedule(dynamic, 512) reduction(max : maxAccel, maxSignal, maxSpeed) \
    reduction(+ : interactions)
  for (std::size_t q = 0; q < n; ++q) {
    const std::size_t i = only ? only[q] : q;
    if (role[i] != Role::Soil) continue;
    const PhaseConstants& ph = phases[mat[i]];
    // porous: the water acts through PorousFlowBuiNguyen2017.hpp; a sub-step holds its share.
    const bool skipWater = ph.porous || withoutWater;
    const VecD xi = x[i], vi = v[i];
    const double rhoi = rho[i], pOverRho2i = pRho2[i]; // p / rho^2 of the water at i
    // The water pair's force on the water is m_w m~_i (...): on i, m_w (m~_i / m_i) (...).
    const double rhoiSeen = rhoSeen[i], waterMassScale = rhoSeen[i] / rhoi;
    const std::uint32_t ri = rank[i];
    const bool tensileI = tensile[ri];
    const SymTensor sigmaI = sigma[i];
    // The bed's friction takes the effective normal stress: the pair's pore pressure is i's.
    const double bedPore = pore && ph.poreStress == PoreStress::Effective ? 2.0 * pore[ri] : 0.0;
    // No penetration: the walls within r0 < dp that i approaches, their approach summed.
    const double noPenetrationR = ph.wallNoPenetrationDistance * dp;
    const double noPenetrationR2 = noPenetrationR * noPenetrationR;
    VecD approach = VecD::Zero();
    int approached = 0;
    VecD a = VecD::Zero();       // water, viscous and artificial-stress terms
    VecD sumGV = VecD::Zero();   // sum_j V_j grad W (soil and wall neighbours)
    VecD sigmaGV = VecD::Zero(); // sum_j V_j sigma_j . grad W
    MatD vGV = MatD::Zero();     // sum_j V_j v_j (x) grad W
    // Friction beds: the sticking and the sliding traction's terms, the slip, the full friction
    VecD bedStick = VecD::Zero(), bedSlide = VecD::Zero(), bedSlip = VecD::Zero();
    double bedWeight = 0.0, bedLimit = 0.0;
    double drho = 0.0;
    VecD aWater = VecD::Zero(); // sub-cycling: the water pairs' share, apart
    double drhoWater = 0.0;
    std::size_t count = 0;
    // The liquid's pair term, as the water particle has it (WaterContinuityMomentum.hpp).
    const auto waterPair = [&](std::uint32_t j, double F, const VecD& r, double r2, const VecD& vij,
                               double vr, VecD& acc, double& rate) SPH_ALWAYS_INLINE {
      rate += rhoi * vol[j] * F * vr; // eq. 1 with the water's volume
      const PhaseConstants& phj = phases[mat[j]];
      const double mj = mEff[j] * waterMassScale, rhoSum = rhoiSeen + rho[j];
      const double coeff = pOverRho2i + pRho2[j] +
                           artificialViscosityMonaghan1992Pair(vr, r2 + eta2, rhoSum, h, phj.alpha,
                                                               phj.beta, phj.c0);
      acc -= (mj * coeff * F) * r;
      if (phj.nu > 0.0)
        acc += laminarViscosityLoShao2002Pair(mj, phj.nu, r2, F, r2 + eta2, rhoSum) * vij;
    };

    const auto pair = [&](std::uint32_t j, double r2) SPH_ALWAYS_INLINE {
      const Role rj = role[j];
      // A water pair this pass leaves out, before its kernel and velocities are read: the
      // pore water around a submerged porous slide, at every sub-step.
      if (rj == Role::Water && skipWater) return;
      // grad W = F r: the pair's scalars (v_ij . r, the viscosity) multiply F before r.
      const VecD r = xi - x[j];
      const double dist = std::sqrt(r2);
      const double F = kernel.F(dist);
      const VecD vij = vi - v[j];
      const double vr = vij.dot(r);
      if (rj == Role::Water) {
        if (split)
          waterPair(j, F, r, r2, vij, vr, aWater, drhoWater);
        else
          waterPair(j, F, r, r2, vij, vr, a, drho);
        return;
      }
      // A soil neighbour with its own mass, a wall with rho_w V_w (the water pass's mass of
      // a wall carries the porosity of porous soil).
      const double mj = rj == Role::Soil ? p.mass[j] : wallPairMass(p, phases, j),
                   rhoSum = rhoi + rho[j];
      drho += mj * F * vr; // eq. 1 (a wall with its own velocity)
      const bool wall = rj == Role::Wall;
      const PhaseConstants* phj = wall ? &phases[mat[j]] : nullptr;
      const bool noSlip = wall && phj->noSlip;
      // Walls enter the velocity gradient always (a one-sided gradient at a wall reads the
      // column's own settling as compression and feeds it back), but a friction bed with
      // its normal velocity only, vj = vi - n n . (vi - v_w): the bed's shear is the
      // friction's, and the wall's own velocity would read a shear rate of v / dp.
      const bool bed = wall && phj->bedFrictionTan > 0.0;
      const VecD nj = bed ? normal[wallRank[j]] : VecD::Zero();
      if (wall && r2 < noPenetrationR2) {
        const VecD n = nj.squaredNorm() > 0.0 ? nj : VecD(r / dist); // into the soil
        const double vn = n.dot(vij);
        if (vn < 0.0) approach += vn * n, ++approached;
      }
      const VecD vj = noSlip ? vWall[wallRank[j]] : bed ? VecD(vi - nj.dot(vij) * nj) : v[j];
      const VecD gV = (vol[j] * F) * r;
      sumGV += gV;
      sigmaGV += stressDot<Dim>(sigma[j], gV); // eq. 2, the stress of j
      if (bed) {
        // A friction bed: the pair's stress sigma_i + sigma_j takes the Coulomb traction on
        // the bed's plane for i's own slip (walls/BedFrictionCoulomb.hpp), sticking and
        // sliding summed apart and blended after the loop.
        if (nj.squaredNorm() > 0.0) { // zero: no plane here, the usual pair
          SymTensor pair;
          for (int k = 0; k < 6; ++k)
            pair.c[k] = sigmaI.c[k] + sigma[j].c[k];
          addIsotropic(pair, bedPore);
          const BedPairTraction<Dim> b =
              bedPairTraction<Dim>(pair, nj, phj->bedFrictionTan, VecD(vi - v[j]));
          const double gn = nj.dot(gV);
          const VecD dStick = b.stick - b.tau, dSlide = b.slide - b.tau;
          bedStick += gn * dStick + dStick.dot(gV) * nj;
          bedSlide += gn * dSlide + dSlide.dot(gV) * nj;
          bedSlip += std::abs(gn) * b.slipAlong;
          bedWeight += std::abs(gn);
          bedLimit += b.limit * std::abs(gn);
        }
      }
      vGV += vj * gV.transpose();
      if (!wall || noSlip) // eq. 2, artificial viscosity
        a -= (mj *
              artificialViscosityMonaghan1992Pair(noSlip ? (vi - vj).dot(r) : vr, r2 + eta2, rhoSum,
                                                  h, ph.alpha, ph.beta, ph.c0) *
              F) *
             r;
      if (!anyTensile || wall) return;
      const std::uint32_t rankJ = rank[j]; // a soil neighbour
      if (tensileI | tensile[rankJ]) {     // eq. 2, artificial stress
        const double f = artificialStressFactor(kernel.W(dist) * invWdp, ph.artificialStressN);
        SymTensor Rij;
        for (int k = 0; k < 6; ++k)
          Rij.c[k] = f * (R[ri].c[k] + R[rankJ].c[k]);
        a += (mj * F) * stressDot<Dim>(Rij, r);
      }
    };

    bool pairwise = true;
    // Soil-soil pairs without an artificial stress term (most of them) four (AVX2) or two
    // (SSE2) at a time, the others (walls, water, tensile j) one by one, in the order of the
    // neighbours; an artificial stress term at i: every pair is the pair-by-pair loop's.
    [[maybe_unused]] const auto plainSoil = [&](std::uint32_t j) SPH_ALWAYS_INLINE {
      return role[j] == Role::Soil && !(anyTensile && tensile[rank[j]]);
    };
#if defined(SPH_SOIL_PAIRS_FOUR_WIDE)
    if constexpr (fourWide)
      if (!(anyTensile && tensileI)) {
        // One call into the AVX2 code a particle.
        pairwise = false;
        const SoilPairsFourWideInputs c{x,    v,    rho, p.mass.data(),     vol,    sigma, xi, vi,
                                        rhoi, eta2, h,   -ph.alpha * ph.c0, ph.beta};
        SoilPairSums sums = SoilPairSums::load(a, drho, sumGV, sigmaGV, vGV);
        const auto one = [&](std::uint32_t j, double r2) SPH_ALWAYS_INLINE {
          sums.store(a, drho, sumGV, sigmaGV, vGV);
          pair(j, r2);
          sums = SoilPairSums::load(a, drho, sumGV, sigmaGV, vGV);
        };
        NeighbourRanges<Dim> range;
        const int ranges = neighbourRangesAround<Dim, Mode>(*in.cells, xi, range);
        count += soilPairsFourWide(c, kernel, support2, range.data(), ranges, plainSoil, one, sums);
        sums.store(a, drho, sumGV, sigmaGV, vGV);
      }
#endif
#if defined(SPH_SOIL_PAIRS_TWO_WIDE)
    if constexpr (twoWide && KernelTwoWide<Kernel>::available)
      if (!(anyTensile && tensileI)) {
        pairwise = false;
        const SoilPairsTwoWideInputs<Kernel> c{x,
                                               v,
                                               rho,
                                               p.mass.data(),
                                               vol,
                                               sigma,
                                               _mm_loadu_pd(xi.data()),
                                               _mm_loadu_pd(vi.data()),
                                               _mm_set1_pd(rhoi),
                                               _mm_set1_pd(eta2),
                                               _mm_set1_pd(h),
                                               _mm_set1_pd(-ph.alpha * ph.c0),
                                               _mm_set1_pd(ph.beta),
                                               KernelTwoWide<Kernel>(kernel)};
        SoilPairSums sums = SoilPairSums::load(a, drho, sumGV, sigmaGV, vGV);
        forEachNeighbourTwoAtATime<Dim, Mode>(
            *in.cells, x, xi, support2, count, plainSoil,
            [&](std::uint32_t j0, std::uint32_t j1, const double* r2)
                SPH_ALWAYS_INLINE { soilPairsTwoWide(c, j0, j1, _mm_loadu_pd(r2), sums); },
            [&](std::uint32_t j, double r2) SPH_ALWAYS_INLINE {
              sums.store(a, drho, sumGV, sigmaGV, vGV);
              pair(j, r2);
              sums = SoilPairSums::load(a, drho, sumGV, sigmaGV, vGV);
            });
        sums.store(a, drho, sumGV, sigmaGV, vGV);
      }
#endif
    if (pairwise) forEachNeighbourCounted<Dim, Mode>(*in.cells, x, xi, support2, count, pair);

    if (bedWeight > 0.0) {
      // The sliding share: i's mean slip against what full friction takes off in a step of
      // the soil's sound-speed limit (a state-only scale: restarts stay exact).
      const double s =
          bedFrictionBlend((bedSlip / bedWeight).norm(), bedLimit / rhoi, in.cfl * h / ph.c0);
      sigmaGV += bedStick + s * (bedSlide - bedStick);
    }
    a += (stressDot<Dim>(sigmaI, sumGV) + sigmaGV) / rhoi + in.g;
    // The approach's mean removed within the soil's time-step scale (WallNoPenetration.hpp).
    if (approached > 0) a -= approach * (ph.c0 / (approached * in.cfl * h));
    if (split) {
      a += aWater;
      drho += drhoWater;
      (*out.couplingAccel)[ri] = aWater;
      (*out.couplingDensityRate)[ri] = drhoWater;
    }
    const MatD gradV = vGV - vi * sumGV.transpose();
    (*out.accel)[i] = a;
    (*out.densityRate)[i] = drho;
    (*out.strainRate)[ri] = strainRateFromVelocityGradient<Dim>(gradV);
    (*out.spin)[ri] = spinFromVelocityGradient<Dim>(gradV);
    interactions += count;
    maxAccel = std::max(maxAccel, a.norm());
    const double speed = vi.norm();
    maxSpeed = std::max(maxSpeed, speed);
    maxSignal = std::max(maxSignal, ph.c0 + speed);
  }
  return RateStats{maxAccel, maxSignal, maxSpeed, interactions};
}

/// The pass, its pair loop compiled for the grid's halo or its absence (as the water pass) and
/// for the pairs' width that pairsFourWideChosen() picks.
template <int Dim, class Kernel>
RateStats soilMomentumBui2008(const Kernel& kernel, const RateInputs<Dim>& in,
                              const PairFactors& factors, const ArtificialStressField& stressR,
                              double dp, const SoilRateOutputs<Dim>& out) {
  return in.cells->withHaloMode([&](auto mode) {
    constexpr HaloMode M = decltype(mode)::value;
    if constexpr (Dim == 2) // 3D: pair by pair in both
      if (pairsFourWideChosen())
        return soilMomentumBui2008On<Dim, M, Kernel, PairLanes::Four>(kernel, in, factors, stressR,
                                                                      dp, out);
    return soilMomentumBui2008On<Dim, M, Kernel, PairLanes::Two>(kernel, in, factors, stressR, dp,
                                                                 out);
  });
}

} // namespace sph
