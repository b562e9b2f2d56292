#pragma once
// The water in and beside porous soil at t = 0 (share/docs/sphGenerate.md, "Pore water"): the
// porous coupling (physics/PorousFlowBuiNguyen2017.hpp) reads a water particle's density as its
// superficial density eps rho_w, eps the porosity the soil around it leaves, and its pressure as
// p_EOS(rho / eps). A water particle given the pore water's pressure p then needs the density
// eps rho_w(p) and the mass eps rho_w(p) V of the water its lattice cell V holds.
#include "core/ParticleSet.hpp"
#include "kernels/Kernel.hpp"
#include "materials/MaterialTable.hpp"

namespace sph {

/// Gives every water particle of `p` (material ids index `materials`; the ids beyond them are
/// wall patches) the density eps rho_w(p) and mass eps rho_w(p) cellVolume of its pressure p,
/// eps by the solver's estimate with its kernel and smoothing length h. Keeps the order of `p`.
template <int Dim>
void setSuperficialDensity(ParticleSet<Dim>& p, const MaterialTable& materials, KernelType kernel,
                           double h, double cellVolume);

} // namespace sph
