#pragma once
// The registry of what travels with a particle from one step to the next: every field of the
// particle set, the prescribed walls' accelerations (read by the next step's first wall
// pass), and for the leapfrog the rates its first kick reuses. The cell sort permutes these
// arrays, and a migration between subdomains must carry the same list. Arrays that are not
// listed (the symplectic step's start-of-step copies, the passes' work arrays) are rebuilt
// within a step.
#include "core/ParticleSet.hpp"
#include "time/Integrator.hpp"

#include <vector>

namespace sph {

/// Calls f(name, vector&) for each carried array. wallAccel: null when no wall moves.
template <int Dim, class F>
void forEachCarriedField(ParticleSet<Dim>& p, IntegratorState<Dim>& s,
                         std::vector<Vec<Dim>>* wallAccel, IntegratorType integrator, F&& f) {
  p.forEachField(f);
  if (wallAccel) f("wallAcceleration", *wallAccel);
  if (integrator != IntegratorType::Leapfrog) return;
  f("acceleration", s.accel);
  f("densityRate", s.densityRate);
  // Soil and porous fields exist only where the case has them (empty otherwise).
  if (!s.strainRate.empty()) {
    f("strainRate", s.strainRate);
    f("spin", s.spin);
  }
  if (!s.waterAtSoil.pressure.empty()) {
    f("waterAtSoilPressure", s.waterAtSoil.pressure);
    f("waterAtSoilDensity", s.waterAtSoil.density);
  }
  if (!s.porosity.empty()) f("porosity", s.porosity);
  if (!s.couplingAccel.empty()) {
    f("couplingAcceleration", s.couplingAccel);
    f("couplingDensityRate", s.couplingDensityRate);
  }
}

} // namespace sph
