#pragma once
// The registry of what travels with a particle from one step to the next: every field of the
// particle set, the prescribed walls' accelerations (read by the next step's first wall
// pass), and for the leapfrog the rates its first kick reuses. The cell sort permutes these
// arrays, and a migration between subdomains must carry the same list. Arrays that are not
// listed (the symplectic step's start-of-step copies, the passes' work arrays) are rebuilt
// within a step.
#include "core/ParticleSet.hpp"
#include "materials/Spin.hpp"
#include "time/Integrator.hpp"

#include <vector>

namespace sph {

/// Calls f(name, vector&, zero) for the carried arrays whose entries are zero at every particle
/// but the soil's: the soil's kinematics, the water at it and the water's share of its rates,
/// which only the soil passes write, at soil particles.
template <int Dim, class F>
void forEachSoilCarriedField(IntegratorState<Dim>& s, IntegratorType integrator, F&& f) {
  if (integrator != IntegratorType::Leapfrog) return;
  // They exist only where the case has soil (empty otherwise).
  if (!s.strainRate.empty()) {
    f("strainRate", s.strainRate, SymTensor{});
    f("spin", s.spin, Spin{});
  }
  if (!s.waterAtSoil.pressure.empty()) {
    f("waterAtSoilPressure", s.waterAtSoil.pressure, 0.0);
    f("waterAtSoilDensity", s.waterAtSoil.density, 0.0);
  }
  if (!s.couplingAccel.empty()) {
    f("couplingAcceleration", s.couplingAccel, Vec<Dim>::Zero().eval());
    f("couplingDensityRate", s.couplingDensityRate, 0.0);
  }
}

/// Calls f(name, vector&, keep, zero) for the particle set's soil state, `zero` at every
/// particle whose role fails keep(role): the stress, which a water particle does not carry (its
/// stress is -p I, from its pressure) and a wall's every wall pass writes from its neighbours
/// (walls/WallAdami2012.hpp), and the plastic strain, the soil's alone. In a case without soil
/// both are zero but at the walls before the first wall pass writes them: the cell sort
/// clears them instead of moving them.
template <int Dim, class F>
void forEachSoilStateField(ParticleSet<Dim>& p, F&& f) {
  f(
      "stress", p.stress, [](Role r) { return r != Role::Water; }, SymTensor{});
  f(
      "plasticStrain", p.plasticStrain, [](Role r) { return r == Role::Soil; }, 0.0);
}

/// Calls f(name, vector&) for each carried array. wallAccel: null when no wall moves. soilApart:
/// not those of forEachSoilCarriedField and forEachSoilStateField (the cell sort treats them
/// apart).
template <int Dim, class F>
void forEachCarriedField(ParticleSet<Dim>& p, IntegratorState<Dim>& s,
                         std::vector<Vec<Dim>>* wallAccel, IntegratorType integrator, F&& f,
                         bool soilApart = false) {
  p.forEachField([&](const char* name, auto& field) {
    const void* at = &field;
    if (soilApart && (at == &p.stress || at == &p.plasticStrain)) return;
    f(name, field);
  });
  if (wallAccel) f("wallAcceleration", *wallAccel);
  if (integrator != IntegratorType::Leapfrog) return;
  f("acceleration", s.accel);
  f("densityRate", s.densityRate);
  if (!s.porosity.empty()) f("porosity", s.porosity);
  if (!soilApart)
    forEachSoilCarriedField<Dim>(
        s, integrator, [&](const char* name, auto& field, const auto&) { f(name, field); });
}

} // namespace sph
