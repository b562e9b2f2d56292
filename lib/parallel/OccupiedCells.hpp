#pragma once
// The cells of the global grid that hold particles, with the summed cost of their particles:
// what Zoltan partitions. A wall particle costs `wall` where its cell's 3^D block holds water
// or soil, `wallFar` where not (parallel/WallsBesideFluid.hpp). A cell is the unit of ownership, so
// the particles of one cell (also those exactly on a cut plane) always go to the same subdomain.
#include "core/ParticleSet.hpp"
#include "neighbours/CellList.hpp"
#include "parallel/DecomposeSettings.hpp"

#include <cstdint>
#include <vector>

namespace sph {

template <int Dim>
struct OccupiedCells {
  std::vector<std::uint32_t> cell;     // grid indices (CellList::cellOf), ascending
  std::vector<Vec<Dim>> centre;        // parallel to cell
  std::vector<double> weight;          // parallel to cell: the sum of its particles' kind weights
  std::vector<std::uint8_t> fluidNear; // parallel to cell: its 3^D block holds fluid
  std::vector<std::size_t> slotOfParticle; // per particle: its cell's position in `cell`
};

/// Throws InputError naming the first particle outside the grid's domain.
template <int Dim>
OccupiedCells<Dim> occupiedCells(const CellList<Dim>& grid, const ParticleSet<Dim>& p,
                                 const KindWeights& weights);

/// The same from each particle's cell: cellOfParticle[i] and role[i] for the particles of
/// [0, cellOfParticle.size()) (a run's owned particles by their cell at the last sort).
/// fluidNear: per particle, whether its cell's 3^D block holds fluid (a run's rank, which knows
/// it from its halo: fluidNearOwned); null: from these particles, when they are all the case's.
template <int Dim>
OccupiedCells<Dim> occupiedCellsOf(const CellList<Dim>& grid,
                                   const std::vector<std::uint32_t>& cellOfParticle,
                                   const std::vector<Role>& role, const KindWeights& weights,
                                   const std::vector<std::uint8_t>* fluidNear = nullptr);

extern template OccupiedCells<2> occupiedCellsOf<2>(const CellList<2>&,
                                                    const std::vector<std::uint32_t>&,
                                                    const std::vector<Role>&, const KindWeights&,
                                                    const std::vector<std::uint8_t>*);
extern template OccupiedCells<3> occupiedCellsOf<3>(const CellList<3>&,
                                                    const std::vector<std::uint32_t>&,
                                                    const std::vector<Role>&, const KindWeights&,
                                                    const std::vector<std::uint8_t>*);
extern template OccupiedCells<2> occupiedCells<2>(const CellList<2>&, const ParticleSet<2>&,
                                                  const KindWeights&);
extern template OccupiedCells<3> occupiedCells<3>(const CellList<3>&, const ParticleSet<3>&,
                                                  const KindWeights&);

} // namespace sph
