#pragma once
// The fused neighbour pass of paper eqs. 1-2 for water particles (soil particles are left to
// the soil pass, walls get zero rates): density rate (continuity
// with delta-SPH diffusion) and acceleration (pressure, artificial and laminar viscosity,
// gravity) in one gather loop. Each particle sums its own neighbours: no atomics, no locks.
#include "core/Inline.hpp"
#include "core/ParticleSet.hpp"
#include "kernels/KernelTwoWide.hpp"
#include "neighbours/ForEachNeighbour.hpp"
#include "physics/ArtificialViscosityMonaghan1992.hpp"
#include "physics/DensityDiffusionFourtakas2019.hpp"
#include "physics/LaminarViscosityLoShao2002.hpp"
#include "physics/Pairs.hpp"
#include "physics/WaterPairsFourWide.hpp"
#include "physics/WaterPairsTwoWide.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace sph {

/// The water pass takes the water-water pairs of one material as Lanes says (PairLanes: ByCpu,
/// four at a time with AVX2, else two), or as the tests ask.
template <int Dim, HaloMode Mode, class Kernel, PairLanes Lanes = PairLanes::ByCpu>
RateStats waterContinuityMomentumOn(const Kernel& kernel, const RateInputs<Dim>& in,
                                    PairFactors& factors, std::vector<Vec<Dim>>& accel,
                                    std::vector<double>& densityRate) {
  using VecD = Vec<Dim>;
  const ParticleSet<Dim>& p = *in.p;
  const PhaseTable& phases = *in.phases;
  const VecD* x = p.position.data();
  const VecD* v = p.velocity.data();
  const double* rho = p.density.data();
  const Role* role = p.role.data();
  const std::uint16_t* mat = p.material.data();
  const VecD* vWall = in.wallViscousVelocity->data(); // by wall rank
  const std::uint32_t* wallRank = in.wallList->rank.data();
  const double h = in.h, support2 = kernel.support() * kernel.support();
  const double eta2 = 0.01 * h * h;
  const VecD g = in.g;
  const std::size_t n = p.owned, all = p.size();

  factors.resize(all);
  double* rhoSeen = factors.density.data();
  double* mEff = factors.mass.data();
  double* vol = factors.volume.data();
  double* pRho2 = factors.pOverRho2.data();
  const double* waterRho = in.waterAtSoil ? in.waterAtSoil->density.data() : nullptr;
  const double* waterP = in.waterAtSoil ? in.waterAtSoil->pressure.data() : nullptr;
  const std::uint32_t* soilRank = in.soilList ? in.soilList->rank.data() : nullptr;
  const double* eps = in.porosity ? in.porosity->data() : nullptr;
#pragma omp parallel for schedule(static)
  for (std::size_t j = 0; j < all; ++j) {
    const double invRho = 1.0 / rho[j];
    if (eps && role[j] == Role::Soil && phases[mat[j]].porous) {
      rhoSeen[j] = rho[j];
      mEff[j] = 0.0;
      vol[j] = p.mass[j] * invRho;
      pRho2[j] = 0.0;
      continue;
    }
    if (role[j] == Role::Soil && waterRho) {
      const std::uint32_t k = soilRank[j]; // the water at soil is by soil rank
      if (waterRho[k] > 0.0) {
        const double V = p.mass[j] * invRho, invRhoW = 1.0 / waterRho[k];
        rhoSeen[j] = waterRho[k];
        mEff[j] = waterRho[k] * V;
        vol[j] = V;
        pRho2[j] = waterP[k] * invRhoW * invRhoW;
        continue;
      }
    }
    rhoSeen[j] = rho[j];
    mEff[j] = role[j] == Role::Wall ? wallPairMass(p, phases, j) : p.mass[j];
    vol[j] = mEff[j] * invRho;
    pRho2[j] = p.pressure[j] * invRho * invRho;
    if (eps && role[j] == Role::Water) { // rho is the superficial density eps rho_w
      const double rhoW = rho[j] / eps[j];
      rhoSeen[j] = rhoW;
      mEff[j] = rhoW * vol[j];
      pRho2[j] = p.pressure[j] / (rhoW * rhoW);
    }
  }

  double maxAccel = 0.0, maxSignal = 0.0, maxSpeed = 0.0;
  std::size_t interactions = 0;
  [[maybe_unused]] const bool fourWide =
      Lanes == PairLanes::Four || (Lanes == PairLanes::ByCpu && pairsFourWideChosen());

#pragma omp parallel for schedule(dynamic, 512) reduction(max : maxAccel, maxSignal, maxSpeed) \
    reduction(+ : interactions)
  for (std::size_t i = 0; i < n; ++i) {
    if (role[i] == Role::Wall) {
      accel[i] = VecD::Zero();
      densityRate[i] = 0.0;
      continue;
    }
    if (role[i] == Role::Soil) continue; // the soil pass (SoilMomentumBui2008) owns its rates
    const PhaseConstants& ph = phases[mat[i]];
    const VecD xi = x[i], vi = v[i];
    const double rhoi = rhoSeen[i], pOverRho2i = pRho2[i];
    const double epsi = eps ? eps[i] : 1.0;
    const std::uint16_t mati = mat[i];
    const double rho0OverC02 = ph.rho0 / (ph.c0 * ph.c0), deltaHc0 = ph.delta * h * ph.c0;
    const double alpha = ph.alpha, beta = ph.beta, c0 = ph.c0, nu = ph.nu;
    const bool laminar = nu > 0.0, diffusive = ph.delta > 0.0;
    VecD a = VecD::Zero();
    double drho = 0.0, diffusion = 0.0;
    std::size_t count = 0;

    const auto pair = [&](std::uint32_t j, double r2) SPH_ALWAYS_INLINE {
      const VecD r = xi - x[j];
      const double F = kernel.F(std::sqrt(r2));
      const double rhoj = rhoSeen[j], mj = mEff[j];
      const VecD vij = vi - v[j];
      const double vr = vij.dot(r), r2Eta2 = r2 + eta2, rhoSum = rhoi + rhoj;
      // eq. 1: continuity
      drho += mj * vr * F;
      // eq. 2 with sigma = -p I: -(p_i/rho_i^2 + p_j/rho_j^2); the symmetric form keeps a
      // resting column at rest and conserves momentum pair by pair.
      double coeff = pOverRho2i + pRho2[j];
      if (role[j] != Role::Wall) {
        double invR2Eta2;
        if (vr < 0.0) { // approaching: one division for 1/(r^2+eta^2) and 1/rho_ij of the AV
          const double inv = 1.0 / (r2Eta2 * rhoSum);
          invR2Eta2 = inv * rhoSum;
          coeff += artificialViscosityMonaghan1992Inv(vr, invR2Eta2, h, alpha, beta, c0,
                                                      2.0 * inv * r2Eta2);
        } else {
          invR2Eta2 = 1.0 / r2Eta2;
        }
        if (laminar) a += laminarViscosityLoShao2002Inv(mj, nu, r2, F, invR2Eta2, rhoSum) * vij;
        if (diffusive && mat[j] == mati)
          diffusion += densityDiffusionFourtakas2019(rhoi, rhoj, -g.dot(r), rho0OverC02, deltaHc0,
                                                     vol[j], F, r2, invR2Eta2);
      } else if (phases[mat[j]].noSlip) {
        // Adami 2012: viscous terms with the extrapolated ghost velocity 2 v_w - v~.
        const VecD vg = vi - vWall[wallRank[j]];
        const double inv = 1.0 / (r2Eta2 * rhoSum), invR2Eta2 = inv * rhoSum;
        coeff += artificialViscosityMonaghan1992Inv(vg.dot(r), invR2Eta2, h, alpha, beta, c0,
                                                    2.0 * inv * r2Eta2);
        if (laminar) a += laminarViscosityLoShao2002Inv(mj, nu, r2, F, invR2Eta2, rhoSum) * vg;
      }
      a -= mj * coeff * F * r;
    };

    bool done = false; // the pairs summed by a wide loop
    [[maybe_unused]] const auto sameWater = [&](std::uint32_t j) SPH_ALWAYS_INLINE {
      return (role[j] != Role::Wall) & (mat[j] == mati); // no branch
    };
#if defined(SPH_WATER_PAIRS_FOUR_WIDE)
    if constexpr (Lanes != PairLanes::One && KernelFourWide<Kernel>::available) {
      if (fourWide) {
        // Water-water pairs of i's material four at a time, the others one by one, in the
        // order of the neighbours: one call into the AVX2 code a particle.
        done = true;
        const WaterPairsFourWideInputs<Dim> c{
            x,    v,  rhoSeen,     mEff,       pRho2,     vol,    xi,
            vi,   g,  rhoi,        pOverRho2i, eta2,      h,      -alpha * c0,
            beta, nu, rho0OverC02, deltaHc0,   diffusive, laminar};
        __m128d sum = _mm_setzero_pd(); // a's (x, y); in 3D its z is a[2] itself
        double noZ = 0.0;
        double& az = Dim == 3 ? a[Dim - 1] : noZ;
        const auto one = [&](std::uint32_t j, double r2) SPH_ALWAYS_INLINE {
          _mm_storeu_pd(a.data(), sum);
          pair(j, r2);
          sum = _mm_loadu_pd(a.data());
        };
        NeighbourRanges<Dim> range;
        const int ranges = neighbourRangesAround<Dim, Mode>(*in.cells, xi, range);
        count += waterPairsFourWide(c, kernel, support2, range.data(), ranges, sameWater, one, sum,
                                    az, drho, diffusion);
        _mm_storeu_pd(a.data(), sum);
      }
    }
#endif
#if defined(SPH_WATER_PAIRS_TWO_WIDE)
    if constexpr (Lanes != PairLanes::One && KernelTwoWide<Kernel>::available) {
      if (!done) {
        // Water-water pairs of i's material (most of them) two at a time, the others (walls,
        // soil, other materials) one by one, in the order of the neighbours.
        done = true;
        const double zi = Dim == 3 ? xi[Dim - 1] : 0.0, vzi = Dim == 3 ? vi[Dim - 1] : 0.0;
        const double gz = Dim == 3 ? g[Dim - 1] : 0.0;
        const WaterPairsTwoWideInputs<Dim, Kernel> c{x,
                                                     v,
                                                     rhoSeen,
                                                     mEff,
                                                     pRho2,
                                                     vol,
                                                     _mm_loadu_pd(xi.data()),
                                                     _mm_loadu_pd(vi.data()),
                                                     _mm_set1_pd(zi),
                                                     _mm_set1_pd(vzi),
                                                     _mm_set1_pd(rhoi),
                                                     _mm_set1_pd(pOverRho2i),
                                                     _mm_set1_pd(eta2),
                                                     _mm_set1_pd(h),
                                                     _mm_set1_pd(-alpha * c0),
                                                     _mm_set1_pd(beta),
                                                     _mm_set1_pd(nu),
                                                     _mm_set1_pd(g[0]),
                                                     _mm_set1_pd(g[1]),
                                                     _mm_set1_pd(gz),
                                                     _mm_set1_pd(rho0OverC02),
                                                     _mm_set1_pd(deltaHc0),
                                                     KernelTwoWide<Kernel>(kernel),
                                                     diffusive,
                                                     laminar};
        __m128d sum = _mm_setzero_pd(); // a's (x, y); in 3D its z is a[2] itself
        double noZ = 0.0;
        double& az = Dim == 3 ? a[Dim - 1] : noZ;
        forEachNeighbourTwoAtATime<Dim, Mode>(
            *in.cells, x, xi, support2, count, sameWater,
            [&](std::uint32_t j0, std::uint32_t j1, const double* r2) SPH_ALWAYS_INLINE {
              waterPairsTwoWide(c, j0, j1, _mm_loadu_pd(r2), sum, az, drho, diffusion);
            },
            [&](std::uint32_t j, double r2) SPH_ALWAYS_INLINE {
              _mm_storeu_pd(a.data(), sum);
              pair(j, r2);
              sum = _mm_loadu_pd(a.data());
            });
        _mm_storeu_pd(a.data(), sum);
      }
    }
#endif
    if (!done) forEachNeighbourCounted<Dim, Mode>(*in.cells, x, xi, support2, count, pair);

    a += g;
    accel[i] = a;
    // Porous soil: the rate of rho_w, times eps, is that of the superficial density eps rho_w.
    densityRate[i] = epsi * (drho + diffusion);
    interactions += count;
    maxAccel = std::max(maxAccel, a.norm());
    const double speed = vi.norm();
    maxSpeed = std::max(maxSpeed, speed);
    // The pore water's sound speed is c0 too: its pressure p_EOS(rho / eps) rises at
    // (c0^2 / eps) D rho/Dt = -rho_w c0^2 div v, and the pair terms accelerate it by
    // -(1 / rho_w) grad p.
    maxSignal = std::max(maxSignal, ph.c0 + speed);
  }
  return RateStats{maxAccel, maxSignal, maxSpeed, interactions};
}

/// The pass, its pair loop compiled for the grid's halo or its absence (the most visited loop
/// of a run: a serial run's has no halo test).
template <int Dim, class Kernel>
RateStats waterContinuityMomentum(const Kernel& kernel, const RateInputs<Dim>& in,
                                  PairFactors& factors, std::vector<Vec<Dim>>& accel,
                                  std::vector<double>& densityRate) {
  return in.cells->withHaloMode([&](auto mode) {
    return waterContinuityMomentumOn<Dim, decltype(mode)::value>(kernel, in, factors, accel,
                                                                 densityRate);
  });
}

} // namespace sph
