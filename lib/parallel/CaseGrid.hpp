#pragma once
// The global neighbour grid of a case: the solver's cell list (cells of one kernel support 2h
// over the domain), built as a run would build it from these particles. The decomposition
// owns whole cells of this grid, so that every subdomain's neighbour search sees the same
// cells as the serial run.
#include "core/ParticleSet.hpp"
#include "io/CaseDirectory.hpp"
#include "neighbours/CellList.hpp"

namespace sph {

template <int Dim>
struct CaseGrid {
  CellList<Dim> cells;
  double dp = 0.0, h = 0.0;
};

/// Reads system/controlDict and constant/materials (every key checked, as a run checks them)
/// and derives dp, h and the domain as the solver does (solver/CaseSetup.hpp resolveCase):
/// controlDict's domain, or the particles' bounding box grown. InputError naming the file and
/// key for a bad dictionary, naming the particle for one outside the domain, for no particle.
/// The particles are lent to the solver's setup and given back, on an error too.
template <int Dim>
CaseGrid<Dim> caseGrid(const CaseDirectory& caseDir, ParticleSet<Dim>& particles);

extern template CaseGrid<2> caseGrid<2>(const CaseDirectory&, ParticleSet<2>&);
extern template CaseGrid<3> caseGrid<3>(const CaseDirectory&, ParticleSet<3>&);

} // namespace sph
