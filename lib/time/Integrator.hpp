#pragma once
// Time integrators (`integrator`, share/docs/sphSolve.md). Both advance every integrated non-wall
// particle; walls are moved by their prescribed motion. The density update recomputes the EOS
// pressure.
//
// symplectic (default): position-Verlet predictor-corrector as in DualSPHysics, two rate
//   evaluations per step; exact restarts, since each step starts from the state alone.
// leapfrog: kick-drift-kick, one rate evaluation per step; the first kick reuses the rates
//   of the previous step's end, recomputed from the state at the start of a run and after
//   each write (so that a run resumed from a written time continues exactly as the run did).
#include "core/Inline.hpp"
#include "core/ParticleSet.hpp"
#include "materials/Spin.hpp"
#include "neighbours/RoleIndex.hpp"
#include "physics/PhaseConstants.hpp"
#include "physics/SoilWaterInterface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace sph {

enum class IntegratorType { Symplectic, Leapfrog };

template <int Dim>
struct IntegratorState {
  std::vector<Vec<Dim>> accel, x0, v0;
  std::vector<double> densityRate, rho0;
  // The soil list (rebuilt at each sort); empty in a case without soil. The soil's arrays
  // below are indexed by its rank and sized for it (neighbours/RoleIndex.hpp).
  SoilIndex soilList;
  // Soil: kinematics of the last rate evaluation and the start-of-step stress. Empty in a
  // case without soil.
  std::vector<SymTensor> strainRate, stress0;
  std::vector<Spin> spin;
  WaterAtSoil waterAtSoil; // the water's pressure at each soil particle, of the same evaluation
  // Porous soil: the porosity at water and wall particles, of the same evaluation; or empty.
  std::vector<double> porosity;
  // Soil sub-cycling (time/SoilSubCycling.hpp): the water's share of each soil particle's
  // acceleration and density rate in the same evaluation, by soil rank; or empty.
  std::vector<Vec<Dim>> couplingAccel;
  std::vector<double> couplingDensityRate;
  // What the case has (resize's flags), whatever this rank's share of the soil.
  bool soil = false, soilSubCycling = false;

  /// The pore water's pressure of water particle i from its superficial density.
  double waterPressure(const ParticleSet<Dim>& p, const PhaseConstants& ph, std::size_t i) const {
    return ph.eos.pressure(porosity.empty() ? p.density[i] : p.density[i] / porosity[i]);
  }

  /// Keeps particle i's start-of-step state (for the corrector and a failed step's restore).
  void saveStart(const ParticleSet<Dim>& p, std::size_t i) {
    x0[i] = p.position[i];
    v0[i] = p.velocity[i];
    rho0[i] = p.density[i];
    if (p.role[i] == Role::Soil) stress0[soilList.rank[i]] = p.stress[i];
  }

  /// Room for n particles in the per-particle arrays (not the soil's), their entries kept.
  void reserve(std::size_t n) {
    for (auto* v : {&accel, &x0, &v0})
      v->reserve(n);
    for (auto* v : {&densityRate, &rho0})
      v->reserve(n);
    if (!porosity.empty()) porosity.reserve(n);
  }

  /// Sizes the arrays for n particles, and those of the soil for soilList, keeping the entries
  /// they have (a parallel run grows them to its halo after each sort, and the leapfrog carries
  /// some from step to step).
  void resize(std::size_t n, bool withSoil, bool porous = false, bool withSoilSubCycling = false) {
    soil = withSoil;
    soilSubCycling = withSoilSubCycling;
    accel.resize(n, Vec<Dim>::Zero());
    x0.resize(n, Vec<Dim>::Zero());
    v0.resize(n, Vec<Dim>::Zero());
    densityRate.resize(n, 0.0);
    rho0.resize(n, 0.0);
    const std::size_t ns = soil ? soilList.size() : 0;
    strainRate.resize(ns);
    stress0.resize(ns);
    spin.resize(ns);
    waterAtSoil.resize(ns);
    porosity.resize(porous ? n : 0, 1.0);
    couplingAccel.resize(soilSubCycling ? ns : 0, Vec<Dim>::Zero());
    couplingDensityRate.resize(soilSubCycling ? ns : 0, 0.0);
  }
};

/// Soil particle i before its model's stress update: its density clamped to the packing range
/// (its model's densityMin/Max), and the stress the model updates from `start`: the effective
/// stress sigma + p~ I of the water's pressure p~ there (materials/SoilWaterInteraction.hpp),
/// or the total stress.
template <int Dim>
SPH_ALWAYS_INLINE inline SymTensor
soilStressToUpdate(ParticleSet<Dim>& p, const IntegratorState<Dim>& s, const PhaseConstants& ph,
                   std::size_t i, const SymTensor& start) {
  p.density[i] = std::clamp(p.density[i], ph.soilDensityMin, ph.soilDensityMax);
  SymTensor sigma = start;
  // Terzaghi: the yield surface bounds sigma' = sigma + p~ I
  if (ph.poreStress == PoreStress::Effective)
    addIsotropic(sigma, s.waterAtSoil.pressure[s.soilList.rank[i]]);
  return sigma;
}

/// Soil particle i after its model updated sigma (soilStressToUpdate's): its total stress (with
/// total stress, kept at least as compressive as p~), p = -I1/3 of it, and the plastic strain
/// increment eps added to `plastic`.
template <int Dim>
SPH_ALWAYS_INLINE inline void
storeUpdatedSoilStress(ParticleSet<Dim>& p, const IntegratorState<Dim>& s, const PhaseConstants& ph,
                       std::size_t i, SymTensor sigma, double eps, double* plastic) {
  const double pore = s.waterAtSoil.pressure[s.soilList.rank[i]];
  if (ph.poreStress == PoreStress::Effective)
    addIsotropic(sigma, -pore);
  else
    carryWaterPressure(sigma, pore);
  p.stress[i] = sigma;
  p.pressure[i] = -sigma.trace() / 3.0;
  if (plastic) *plastic += eps;
}

/// The constitutive update of soil particle i after its density changed: its model's stress
/// update from `start` over dt (materials/SoilModel.hpp) between soilStressToUpdate and
/// storeUpdatedSoilStress. `plastic` receives the plastic strain increment.
template <int Dim>
SPH_ALWAYS_INLINE inline void updateSoil(ParticleSet<Dim>& p, const IntegratorState<Dim>& s,
                                         const PhaseConstants& ph, std::size_t i,
                                         const SymTensor& start, double dt, double* plastic) {
  SymTensor sigma = soilStressToUpdate(p, s, ph, i, start);
  double eps = 0.0;
  const std::size_t k = s.soilList.rank[i];
  integrateStress(ph.soil, sigma, s.strainRate[k], s.spin[k], dt, eps);
  storeUpdatedSoilStress(p, s, ph, i, sigma, eps, plastic);
}

/// updateSoil of the N soil particles of soil ranks first, first + 1, ..., all of material
/// ph, at once (integrateStressTogether: the same bits as one after the other, the stress
/// updates overlapped), from start[k] (by soil rank k); withPlastic: the plastic strain
/// increments are added to the particles'.
template <int N, int Dim>
SPH_ALWAYS_INLINE inline void updateSoilTogether(ParticleSet<Dim>& p, const IntegratorState<Dim>& s,
                                                 const PhaseConstants& ph,
                                                 const std::vector<SymTensor>& start,
                                                 std::size_t first, double dt, bool withPlastic) {
  SymTensor sigma[N];
  double eps[N];
  StressPoint points[N];
  for (int l = 0; l < N; ++l) {
    const std::size_t k = first + l, i = s.soilList.particle[k];
    sigma[l] = soilStressToUpdate(p, s, ph, i, start[k]);
    eps[l] = 0.0;
    points[l] = StressPoint{&sigma[l], &s.strainRate[k], &s.spin[k], &eps[l]};
  }
  integrateStressTogether<N>(ph.soil, points, dt);
  for (int l = 0; l < N; ++l) {
    const std::size_t i = s.soilList.particle[first + l];
    storeUpdatedSoilStress(p, s, ph, i, sigma[l], eps[l],
                           withPlastic ? &p.plasticStrain[i] : nullptr);
  }
}

/// updateSoil of the owned soil particles from start[k] (by soil rank k), four at a time where
/// four neighbours in the soil list share a material, else two or one (updateSoilTogether);
/// withPlastic: the plastic strain increments are added to the particles'.
template <int Dim>
void updateSoilList(ParticleSet<Dim>& p, const IntegratorState<Dim>& s, const PhaseTable& phases,
                    const std::vector<SymTensor>& start, double dt, bool withPlastic) {
  const std::size_t ns = s.soilList.owned;
  const std::uint32_t* particle = s.soilList.particle.data();
  const auto material = [&](std::size_t k) { return p.material[particle[k]]; };
  // Ranks k, k + 1: together if they share a material.
  const auto two = [&](std::size_t k) SPH_ALWAYS_INLINE {
    const PhaseConstants& ph = phases[material(k)];
    if (material(k + 1) == material(k))
      return updateSoilTogether<2>(p, s, ph, start, k, dt, withPlastic);
    for (std::size_t r = k; r < k + 2; ++r)
      updateSoil(p, s, phases[material(r)], particle[r], start[r], dt,
                 withPlastic ? &p.plasticStrain[particle[r]] : nullptr);
  };
#pragma omp parallel for schedule(static)
  for (std::size_t group = 0; group < ns / 4; ++group) {
    const std::size_t k = 4 * group;
    const auto m = material(k);
    if (material(k + 1) == m && material(k + 2) == m && material(k + 3) == m) {
      updateSoilTogether<4>(p, s, phases[m], start, k, dt, withPlastic);
    } else {
      two(k);
      two(k + 2);
    }
  }
  std::size_t k = ns / 4 * 4;
  if (k + 2 <= ns) two(k), k += 2;
  if (k < ns)
    updateSoil(p, s, phases[material(k)], particle[k], start[k], dt,
               withPlastic ? &p.plasticStrain[particle[k]] : nullptr);
}

/// The water's constitutive update after its density changed: the EOS (of the pore water in
/// porous soil). The soil's is updateSoilList's, after the loop over the particles. Always
/// inlined: the integrators' loops are short, and a call per particle would cost them about a
/// third more.
template <int Dim>
SPH_ALWAYS_INLINE inline void updateWater(ParticleSet<Dim>& p, const IntegratorState<Dim>& s,
                                          const PhaseConstants& ph, std::size_t i) {
  if (p.role[i] == Role::Water) p.pressure[i] = s.waterPressure(p, ph, i);
}

/// Symplectic predictor: saves the start-of-step state and advances to t + dt/2.
template <int Dim>
void symplecticPredict(ParticleSet<Dim>& p, IntegratorState<Dim>& s, const PhaseTable& phases,
                       double dt) {
  const std::size_t n = p.owned;
  const double half = 0.5 * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (p.role[i] == Role::Wall) continue;
    s.saveStart(p, i);
    p.position[i] += half * p.velocity[i];
    p.velocity[i] += half * s.accel[i];
    p.density[i] += half * s.densityRate[i];
    updateWater(p, s, phases[p.material[i]], i);
  }
  updateSoilList(p, s, phases, s.stress0, half, false);
}

/// Symplectic corrector from the rates at t + dt/2. Density by the exact solution of
/// D rho/Dt = -rho div v over the step: rho^{n+1} = rho^n (2 - eps)/(2 + eps).
template <int Dim>
void symplecticCorrect(ParticleSet<Dim>& p, const IntegratorState<Dim>& s, const PhaseTable& phases,
                       double dt) {
  const std::size_t n = p.owned;
  const double half = 0.5 * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (p.role[i] == Role::Wall) continue;
    const Vec<Dim> vNew = s.v0[i] + dt * s.accel[i];
    p.position[i] = s.x0[i] + half * (s.v0[i] + vNew);
    p.velocity[i] = vNew;
    const double eps = -s.densityRate[i] / p.density[i] * dt;
    p.density[i] = s.rho0[i] * (2.0 - eps) / (2.0 + eps);
    updateWater(p, s, phases[p.material[i]], i);
  }
  updateSoilList(p, s, phases, s.stress0, dt, true);
}

/// Puts back the start-of-step state saved by the predictor (a failed step).
template <int Dim>
void symplecticRestore(ParticleSet<Dim>& p, const IntegratorState<Dim>& s,
                       const PhaseTable& phases) {
  for (std::size_t i = 0; i < p.owned; ++i) {
    if (p.role[i] == Role::Wall) continue;
    p.position[i] = s.x0[i];
    p.velocity[i] = s.v0[i];
    p.density[i] = s.rho0[i];
    if (p.role[i] == Role::Water) {
      p.pressure[i] = s.waterPressure(p, phases[p.material[i]], i);
    } else {
      p.stress[i] = s.stress0[s.soilList.rank[i]];
      p.pressure[i] = -p.stress[i].trace() / 3.0;
    }
  }
}

/// Leapfrog: first kick and drift with the current rates (saving the start state). soilApart:
/// the soil's start is saved, and its steps are the sub-cycling's (time/SoilSubCycling.hpp).
template <int Dim>
void leapfrogKickDrift(ParticleSet<Dim>& p, IntegratorState<Dim>& s, const PhaseTable& phases,
                       double dt, bool soilApart = false) {
  const std::size_t n = p.owned;
  const double half = 0.5 * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (p.role[i] == Role::Wall) continue;
    s.saveStart(p, i);
    if (soilApart && p.role[i] == Role::Soil) continue;
    p.position[i] += dt * (p.velocity[i] + half * s.accel[i]);
    // Velocity, density and stress seen by the rate evaluation: predicted to the step's end.
    p.velocity[i] += dt * s.accel[i];
    p.density[i] += dt * s.densityRate[i];
    updateWater(p, s, phases[p.material[i]], i);
  }
  if (!soilApart) updateSoilList(p, s, phases, s.stress0, dt, false);
}

/// Leapfrog: closing kick with the rates at the end of the step (soilApart: not the soil's).
template <int Dim>
void leapfrogKick(ParticleSet<Dim>& p, const IntegratorState<Dim>& s, const PhaseTable& phases,
                  double dt, bool soilApart = false) {
  const std::size_t n = p.owned;
  const double half = 0.5 * dt;
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    if (p.role[i] == Role::Wall || (soilApart && p.role[i] == Role::Soil)) continue;
    // The prediction holds v_n + dt a_n and rho_n + dt D_n: half of each increment is the
    // first kick, so v_{n+1} = v_n + dt/2 (a_n + a_{n+1}) without storing a_n.
    p.velocity[i] = s.v0[i] + 0.5 * (p.velocity[i] - s.v0[i]) + half * s.accel[i];
    p.density[i] = s.rho0[i] + 0.5 * (p.density[i] - s.rho0[i]) + half * s.densityRate[i];
    updateWater(p, s, phases[p.material[i]], i);
  }
  if (!soilApart) updateSoilList(p, s, phases, s.stress0, dt, true);
}

} // namespace sph
