#pragma once
// The rank that owns each cell of the global grid in a parallel run (share/docs/parallel.md,
// "Who owns a cell"), of which each rank keeps its window (the box of its cells and the rings
// around, rankWindows), so that it knows where its particles go and where its halo comes from.
// The run builds its window's part alone (WindowOwners.hpp); the whole map here is sphDecompose
// -report's and the tests' reference. The occupied cells are the decomposition's (each
// processor file holds whole cells) at the start, a rebalance's partition later
// (parallel/Rebalancing); the empty ones within a margin of rings around them, where the
// particles may go, take the owner of the nearest occupied cell, and those beyond are no
// one's until a particle nears them (parallel/CellClaims). Cells are the grid's (global)
// indices here, the window's in the map kept.
#include "neighbours/CellList.hpp"
#include "parallel/OccupiedCells.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace sph {

/// The rings of empty cells around the occupied ones that the map gives owners to at the
/// start: a particle moves less than a cell in a step (the migration stops the run otherwise),
/// so one whose cell's 3^Dim block is owned lands in an owned cell; the migration's claims
/// (parallel/CellClaims) give the unowned cells of a moved particle's block owners before the
/// next step. A rebalance partitions the cells of the last sort, which the particles may have
/// left by a cell since: its map takes kOwnerMarginRings + 1.
constexpr int kOwnerMarginRings = 1;

/// owner: per cell of a grid of `dims` cells per axis, a rank or -1 (empty). Fills the empty
/// cells ring by ring from the occupied ones (a breadth-first growth over the 3^Dim cells
/// around, the cells in index order), so that the result depends on the occupied cells alone,
/// for `rings` rings (the cells within `rings` cells of an occupied one, by the largest
/// distance along an axis); the cells beyond stay -1. Leaves owner as it is when no cell is
/// occupied.
template <int Dim>
void growCellOwners(const std::array<int, Dim>& dims, std::vector<int>& owner, int rings);

/// The map a run builds from a partition of its occupied cells (sphDecompose's, before any
/// particle moves): ownerOfCell per cell of `cells`, then growCellOwners. MPI-free.
template <int Dim>
std::vector<int> cellOwnersOfPartition(const CellList<Dim>& grid, const OccupiedCells<Dim>& cells,
                                       const std::vector<int>& ownerOfCell,
                                       int rings = kOwnerMarginRings);

/// The whole map of a run (WindowOwners.hpp builds a rank's part of it, the tests compare):
/// every rank's occupied cells `cells` (grid indices) with the owner each is to have
/// (`ownerOfCell`, parallel to cells) gathered, a cell that several ranks pass taking the
/// lowest one's owner, then growCellOwners by `rings`. Collective.
template <int Dim>
std::vector<int>
cellOwnersOfRanks(const CellList<Dim>& grid, const std::vector<std::uint32_t>& cells,
                  const std::vector<int>& ownerOfCell, int rings = kOwnerMarginRings);

/// The rings of cells around a rank's owned cells that its window holds (share/docs/parallel.md,
/// "The grid: a window on every rank"): the halo's cells (one ring: a neighbour's cell whose
/// 3^Dim block touches an owned one), the 3^Dim block of a halo cell (the neighbour loops of the
/// halo's particles), and the drift of one step before the migration re-sorts (a particle
/// moves less than a cell of 2h in a step: the time step's CFL bound on the signal speed). The
/// claims (parallel/CellClaims) read the 3^Dim block of a moved particle's cell, two rings out.
constexpr int kWindowRings = 3;

/// The window on `grid` of a rank whose cells' box is [lo, hi] (the grid's cell coordinates):
/// the box grown by kWindowRings, clipped to the grid; no cell when the box is empty (hi < lo).
/// A copy of grid's geometry, without its arrays.
template <int Dim>
CellList<Dim> windowOfBox(const CellList<Dim>& grid, const std::array<int, Dim>& lo,
                          const std::array<int, Dim>& hi);

/// The windows on `grid` (a grid whose window is the whole: owner per cell) of the ranks
/// [0, ranks), in one pass over the map: each windowOfBox of the box of the cells owner gives
/// the rank.
template <int Dim>
std::vector<CellList<Dim>> rankWindows(const CellList<Dim>& grid, const std::vector<int>& owner,
                                       int ranks);

/// owner (per cell of grid, whole) restricted to the cells of window, by its local index.
template <int Dim>
std::vector<int> ownersInWindow(const std::vector<int>& owner, const CellList<Dim>& window);

extern template std::vector<CellList<2>> rankWindows<2>(const CellList<2>&, const std::vector<int>&,
                                                        int);
extern template std::vector<CellList<3>> rankWindows<3>(const CellList<3>&, const std::vector<int>&,
                                                        int);
extern template std::vector<int> ownersInWindow<2>(const std::vector<int>&, const CellList<2>&);
extern template std::vector<int> ownersInWindow<3>(const std::vector<int>&, const CellList<3>&);
extern template CellList<2> windowOfBox<2>(const CellList<2>&, const std::array<int, 2>&,
                                           const std::array<int, 2>&);
extern template CellList<3> windowOfBox<3>(const CellList<3>&, const std::array<int, 3>&,
                                           const std::array<int, 3>&);
extern template void growCellOwners<2>(const std::array<int, 2>&, std::vector<int>&, int);
extern template void growCellOwners<3>(const std::array<int, 3>&, std::vector<int>&, int);
extern template std::vector<int>
cellOwnersOfPartition<2>(const CellList<2>&, const OccupiedCells<2>&, const std::vector<int>&, int);
extern template std::vector<int>
cellOwnersOfPartition<3>(const CellList<3>&, const OccupiedCells<3>&, const std::vector<int>&, int);
extern template std::vector<int> cellOwnersOfRanks<2>(const CellList<2>&,
                                                      const std::vector<std::uint32_t>&,
                                                      const std::vector<int>&, int);
extern template std::vector<int> cellOwnersOfRanks<3>(const CellList<3>&,
                                                      const std::vector<std::uint32_t>&,
                                                      const std::vector<int>&, int);

} // namespace sph
