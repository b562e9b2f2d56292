#include "parallel/OccupiedCells.hpp"

#include "core/Error.hpp"
#include "core/FormatVec.hpp"
#include "parallel/WallsBesideFluid.hpp"

#include <algorithm>

namespace sph {

template <int Dim>
OccupiedCells<Dim> occupiedCells(const CellList<Dim>& grid, const ParticleSet<Dim>& p,
                                 const KindWeights& weights) {
  const std::size_t n = p.owned;
  std::vector<std::uint32_t> cellOfParticle(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (!grid.inside(p.position[i]))
      throw InputError("particle id " + std::to_string(p.id[i]) + " at " +
                       formatVec<Dim>(p.position[i]) + " lies outside the domain " +
                       formatVec<Dim>(grid.lo()) + " - " + formatVec<Dim>(grid.hi()));
    cellOfParticle[i] = grid.cellOf(p.position[i]);
  }
  return occupiedCellsOf<Dim>(grid, cellOfParticle, p.role, weights);
}

template <int Dim>
OccupiedCells<Dim> occupiedCellsOf(const CellList<Dim>& grid,
                                   const std::vector<std::uint32_t>& cellOfParticle,
                                   const std::vector<Role>& role, const KindWeights& weights,
                                   const std::vector<std::uint8_t>* fluidNear) {
  const std::size_t n = cellOfParticle.size();
  OccupiedCells<Dim> cells;
  cells.cell = cellOfParticle;
  std::sort(cells.cell.begin(), cells.cell.end());
  cells.cell.erase(std::unique(cells.cell.begin(), cells.cell.end()), cells.cell.end());
  cells.slotOfParticle.resize(n);
  // Which cells hold fluid, or (given) which blocks do; then each particle's weight.
  std::vector<std::uint8_t> fluid(cells.cell.size(), 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto it = std::lower_bound(cells.cell.begin(), cells.cell.end(), cellOfParticle[i]);
    const auto slot = static_cast<std::size_t>(it - cells.cell.begin());
    cells.slotOfParticle[i] = slot;
    if (fluidNear ? (*fluidNear)[i] != 0 : role[i] != Role::Wall) fluid[slot] = 1;
  }
  cells.fluidNear = fluidNear ? std::move(fluid) : fluidInBlocks<Dim>(grid, cells.cell, fluid);
  cells.weight.assign(cells.cell.size(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t slot = cells.slotOfParticle[i];
    cells.weight[slot] += weights.of(role[i], cells.fluidNear[slot] != 0);
  }
  cells.centre.reserve(cells.cell.size());
  for (std::uint32_t c : cells.cell)
    cells.centre.push_back(grid.centre(c));
  return cells;
}

template OccupiedCells<2> occupiedCellsOf<2>(const CellList<2>&, const std::vector<std::uint32_t>&,
                                             const std::vector<Role>&, const KindWeights&,
                                             const std::vector<std::uint8_t>*);
template OccupiedCells<3> occupiedCellsOf<3>(const CellList<3>&, const std::vector<std::uint32_t>&,
                                             const std::vector<Role>&, const KindWeights&,
                                             const std::vector<std::uint8_t>*);
template OccupiedCells<2> occupiedCells<2>(const CellList<2>&, const ParticleSet<2>&,
                                           const KindWeights&);
template OccupiedCells<3> occupiedCells<3>(const CellList<3>&, const ParticleSet<3>&,
                                           const KindWeights&);

} // namespace sph
