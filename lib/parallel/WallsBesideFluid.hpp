#pragma once
// Which wall particles cost a wall pass's scan: the wall pass (walls/WallAdami2012.hpp) sums the
// fluid around a wall particle only when its cell's 3^D block of cells holds water or soil; one
// with no fluid there takes the empty sums' state without a scan, a fraction of the cost
// (decomposeParDict's `weights { wall; wallFar; }`, share/docs/parallel.md "Why kind weights").
// The same rule where the particles are all known (sphDecompose, from their cells) and on a
// run's rank (from its cell list, its halo included: a block's cells are its own or its halo's).
#include "core/Types.hpp"
#include "neighbours/CellList.hpp"

#include <cstdint>
#include <vector>

namespace sph {

/// Per occupied cell: whether its 3^D block holds fluid. cell: the grid indices of the occupied
/// cells of `grid` (its window the whole grid), ascending; holdsFluid: parallel to cell,
/// whether the cell itself holds a water or soil particle. A pass over the cells, each looking
/// up its 3^D neighbours among them.
template <int Dim>
std::vector<std::uint8_t> fluidInBlocks(const CellList<Dim>& grid,
                                        const std::vector<std::uint32_t>& cell,
                                        const std::vector<std::uint8_t>& holdsFluid);

/// On a run's rank: per owned particle [0, cellOfParticle.size()), whether its cell's 3^D block
/// holds fluid, owned or halo, as the wall pass reads it. `sorted`: the run's cell list of the
/// last sort, the halo built (the particles' order unchanged since); role: of the owned and the
/// halo particles; cellOfParticle: each owned particle's grid index of its cell at that sort.
/// A pass over the particles and one block lookup a cell; fluidBefore and near are resized
/// (kept by the caller: no allocation once they are large enough).
template <int Dim>
void fluidNearOwned(const CellList<Dim>& sorted, const std::vector<Role>& role,
                    const std::vector<std::uint32_t>& cellOfParticle,
                    std::vector<std::uint32_t>& fluidBefore, std::vector<std::uint8_t>& near);

extern template std::vector<std::uint8_t> fluidInBlocks<2>(const CellList<2>&,
                                                           const std::vector<std::uint32_t>&,
                                                           const std::vector<std::uint8_t>&);
extern template std::vector<std::uint8_t> fluidInBlocks<3>(const CellList<3>&,
                                                           const std::vector<std::uint32_t>&,
                                                           const std::vector<std::uint8_t>&);
extern template void fluidNearOwned<2>(const CellList<2>&, const std::vector<Role>&,
                                       const std::vector<std::uint32_t>&,
                                       std::vector<std::uint32_t>&, std::vector<std::uint8_t>&);
extern template void fluidNearOwned<3>(const CellList<3>&, const std::vector<Role>&,
                                       const std::vector<std::uint32_t>&,
                                       std::vector<std::uint32_t>&, std::vector<std::uint8_t>&);

} // namespace sph
