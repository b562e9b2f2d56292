#pragma once
// Multiple time stepping of the soil (controlDict `soilSubCycling yes`, leapfrog): the soil's
// stable step, set by its P-wave speed (125 m/s for the landslide's gravel), is a fraction of
// the water's (c0 = 40 m/s). Inside one leapfrog step dt of the water the soil takes n
// kick-drift-kick sub-steps delta = dt / n of its own stable size: its soil and wall pairs are
// evaluated at every sub-step, while the water's share C of its rates (the water pairs' force
// of the reference paper's coupling, or the porous soil's buoyancy and drag) is held at its
// value of the step's start, as the water holds its own rates over its drift. The last
// sub-step's closing kick adds the change of the water's share over the step,
// (dt - delta)/2 (C(t + dt) - C(t)), so that over the step each soil particle takes the
// impulse dt/2 (C(t) + C(t + dt)) of its water pairs: the opposite of what the water takes in
// its own two half kicks, and the exchange conserves momentum as the single-rate step does.
// With n = 1 the step is the leapfrog's own. (Multiple time stepping after the reversible
// scheme of Tuckerman, Berne & Martyna 1992, J. Chem. Phys. 97:1990, the slow force held
// over the inner steps instead of applied as two impulses; share/docs/sphSolve.md.)
#include "core/ParticleSet.hpp"
#include "neighbours/CellList.hpp"
#include "neighbours/RoleIndex.hpp"
#include "time/Integrator.hpp"

#include <cstdint>
#include <vector>

namespace sph {

/// The most soil sub-steps in one step; a soil yet stiffer shortens the water's step.
inline constexpr int kMaxSoilSubSteps = 16;

/// The sub-cycling's lists and the soil's sub-step state, sized at each sort (in a serial run
/// once: the soil particles keep their role, so their count is fixed; a parallel run's owned
/// soil changes as it migrates).
template <int Dim>
struct SoilSubCycling {
  // The soil a sub-step advances is the soil list's owned particles (state.soilList,
  // neighbours/RoleIndex.hpp: ranks [0, owned)), whose rank k indexes the arrays below and the
  // state's soil arrays; a parallel run's halo soil, ranks [owned, size()), has its volumes
  // (and its artificial stress) computed for the sub-step's pairs too.
  std::vector<std::uint32_t> walls; // the wall particles with soil in their neighbour cells
  // A parallel run's halo walls near soil (empty in a serial run).
  std::vector<std::uint32_t> haloWalls;
  // Per owned soil particle: the sub-step's start, and the water's share held over the step.
  std::vector<Vec<Dim>> v0, heldAccel;
  std::vector<double> rho0, heldDensityRate;
  std::vector<SymTensor> stress0;
  std::vector<std::uint8_t> nearSoil; // per particle: collect()'s marks

  /// The lists for the particles as now sorted (after every cell sort, and in a parallel run
  /// after its halo is built, soil the list of the same order): the owned walls near the soil,
  /// owned or halo, and the halo walls near it (a halo wall takes its owner's state).
  void collect(const ParticleSet<Dim>& p, const CellList<Dim>& cells, const SoilIndex& soil) {
    const std::size_t n = p.owned, all = p.size();
    walls.clear();
    haloWalls.clear();
    nearSoil.assign(all, std::uint8_t{0});
    for (const std::uint32_t i : soil.particle)
      cells.forEachNeighbourRange(p.position[i], [&](std::uint32_t begin, std::uint32_t end) {
        for (std::uint32_t j = begin; j < end; ++j)
          nearSoil[j] |= p.role[j] == Role::Wall;
      });
    for (std::size_t i = 0; i < all; ++i)
      if (nearSoil[i]) (i < n ? walls : haloWalls).push_back(static_cast<std::uint32_t>(i));
    const std::size_t count = soil.owned;
    v0.resize(count);
    heldAccel.resize(count);
    rho0.resize(count);
    heldDensityRate.resize(count);
    stress0.resize(count);
  }

  /// Holds the water's share of the evaluation at the step's start.
  void hold(const IntegratorState<Dim>& s) {
#pragma omp parallel for schedule(static)
    for (std::size_t k = 0; k < s.soilList.owned; ++k) {
      heldAccel[k] = s.couplingAccel[k];
      heldDensityRate[k] = s.couplingDensityRate[k];
    }
  }
};

/// A soil sub-step's first kick and drift with the soil's current rates (its start kept
/// apart: the step's start, x0, v0, rho0 and stress0, stays for a failed step's restore).
template <int Dim>
void soilSubKickDrift(ParticleSet<Dim>& p, const IntegratorState<Dim>& s, SoilSubCycling<Dim>& sub,
                      const PhaseTable& phases, double delta) {
  const std::size_t ns = s.soilList.owned;
  const double half = 0.5 * delta;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < ns; ++k) {
    const std::size_t i = s.soilList.particle[k];
    sub.v0[k] = p.velocity[i];
    sub.rho0[k] = p.density[i];
    sub.stress0[k] = p.stress[i];
    p.position[i] += delta * (p.velocity[i] + half * s.accel[i]);
    p.velocity[i] += delta * s.accel[i];
    p.density[i] += delta * s.densityRate[i];
  }
  updateSoilList(p, s, phases, sub.stress0, delta, false);
}

/// A soil sub-step's closing kick with the rates at its end. correction: (dt - delta) / delta
/// at the step's last sub-step, whose rates carry the water's share of the step's end; 0
/// before it.
template <int Dim>
void soilSubKick(ParticleSet<Dim>& p, const IntegratorState<Dim>& s, const SoilSubCycling<Dim>& sub,
                 const PhaseTable& phases, double delta, double correction) {
  const std::size_t ns = s.soilList.owned;
  const double half = 0.5 * delta;
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < ns; ++k) {
    const std::size_t i = s.soilList.particle[k];
    Vec<Dim> a = s.accel[i];
    double rate = s.densityRate[i];
    if (correction != 0.0) {
      a += correction * (s.couplingAccel[k] - sub.heldAccel[k]);
      rate += correction * (s.couplingDensityRate[k] - sub.heldDensityRate[k]);
    }
    p.velocity[i] = sub.v0[k] + 0.5 * (p.velocity[i] - sub.v0[k]) + half * a;
    p.density[i] = sub.rho0[k] + 0.5 * (p.density[i] - sub.rho0[k]) + half * rate;
  }
  updateSoilList(p, s, phases, sub.stress0, delta, true);
}

} // namespace sph
