#pragma once
// Hydrostatic water and geostatic soil at t = 0 (share/docs/sphGenerate.md, "Initial state"), so a
// run starts in equilibrium instead of with a pressure shock.
//
// Depth d is measured below the top of the particle's own material column: per column of
// width dp across gravity, the highest water (soil) particle + dp/2. Then
//   water:  p = rho0 |g| d_w,  rho = TaitEOS::density(p); d_w below the still water's surface
//           (generateDict waterLevel) when given
//   soil:   sigma_v = -(rho_s |g| d_s + rho_w |g| H_w),  H_w = water column above the soil top
//           sigma_h = K0 sigma_v (both horizontal directions, also out of plane in 2D)
//           p = -trace(sigma) / 3
//   porous soil (a porous coupling: its stress is effective): sigma'_v = -|g| (rho_s d_dry +
//           (rho_s - (1 - n) rho_w) d_wet), d_wet the depth below the soil top and waterLevel
// Walls keep their rest density and zero pressure (the solver extrapolates theirs).
#include "core/ParticleSet.hpp"
#include "materials/MaterialTable.hpp"

#include <optional>
#include <vector>

namespace sph {

/// Sets density, pressure and stress of the water and soil particles of `p`, whose material
/// ids index `materials`. `g`: gravity (m/s^2); a zero g leaves rest density and no stress.
/// Columns are bins of width dp aligned with the lattice (`latticeOrigin`).
template <int Dim>
void setInitialState(ParticleSet<Dim>& p, const MaterialTable& materials, const Vec<Dim>& g,
                     double dp, const Vec<Dim>& latticeOrigin = Vec<Dim>::Zero(),
                     std::optional<double> waterLevel = std::nullopt);

/// 1 for each soil particle of `p` with water above it in its column (the columns of
/// setInitialState), 0 elsewhere.
template <int Dim>
std::vector<char> soilUnderWater(const ParticleSet<Dim>& p, const MaterialTable& materials,
                                 const Vec<Dim>& g, double dp,
                                 const Vec<Dim>& latticeOrigin = Vec<Dim>::Zero());

} // namespace sph
