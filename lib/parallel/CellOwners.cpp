#include "parallel/CellOwners.hpp"

#include "parallel/CellBlock.hpp"
#include "parallel/RankReductions.hpp"

#include <algorithm>
#include <cstdint>
#include <mpi.h>

namespace sph {

template <int Dim>
void growCellOwners(const std::array<int, Dim>& dims, std::vector<int>& owner, int rings) {
  std::vector<std::uint32_t> queue;
  for (std::size_t c = 0; c < owner.size(); ++c)
    if (owner[c] >= 0) queue.push_back(static_cast<std::uint32_t>(c));
  // The queue holds the cells ring after ring: ring `ring`'s end at ringEnd.
  std::size_t ringEnd = queue.size();
  int ring = 0;
  for (std::size_t head = 0; head < queue.size(); ++head) {
    if (head == ringEnd) {
      ++ring;
      ringEnd = queue.size();
    }
    if (ring == rings) break; // the last ring's cells grow no further
    const std::uint32_t c = queue[head];
    forEachCellOfBlock<Dim>(dims, cellCoords<Dim>(dims, c), [&](std::uint32_t n) {
      if (owner[n] >= 0) return;
      owner[n] = owner[c];
      queue.push_back(n);
    });
  }
}

template <int Dim>
std::vector<int> cellOwnersOfPartition(const CellList<Dim>& grid, const OccupiedCells<Dim>& cells,
                                       const std::vector<int>& ownerOfCell, int rings) {
  std::vector<int> owner(grid.globalCellCount(), -1);
  for (std::size_t k = 0; k < cells.cell.size(); ++k)
    owner[cells.cell[k]] = ownerOfCell[k];
  growCellOwners<Dim>(grid.gridDims(), owner, rings);
  return owner;
}

template <int Dim>
std::vector<int> cellOwnersOfRanks(const CellList<Dim>& grid,
                                   const std::vector<std::uint32_t>& cells,
                                   const std::vector<int>& ownerOfCell, int rings) {
  // Each rank's pairs (cell, owner), gathered by rank.
  std::vector<int> mine;
  mine.reserve(2 * cells.size());
  for (std::size_t k = 0; k < cells.size(); ++k) {
    mine.push_back(static_cast<int>(cells[k]));
    mine.push_back(ownerOfCell[k]);
  }
  const int ranks = worldRanks();
  std::vector<int> counts(static_cast<std::size_t>(ranks)), at(static_cast<std::size_t>(ranks));
  const int n = static_cast<int>(mine.size());
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
  int total = 0;
  for (int r = 0; r < ranks; ++r) {
    at[static_cast<std::size_t>(r)] = total;
    total += counts[static_cast<std::size_t>(r)];
  }
  std::vector<int> all(static_cast<std::size_t>(total));
  MPI_Allgatherv(mine.data(), n, MPI_INT, all.data(), counts.data(), at.data(), MPI_INT,
                 MPI_COMM_WORLD);

  std::vector<int> owner(grid.globalCellCount(), -1);
  for (int k = total - 2; k >= 0; k -= 2) // downwards: the lowest rank passing a cell decides
    owner[static_cast<std::size_t>(all[static_cast<std::size_t>(k)])] =
        all[static_cast<std::size_t>(k + 1)];
  growCellOwners<Dim>(grid.gridDims(), owner, rings);
  return owner;
}

template <int Dim>
CellList<Dim> windowOfBox(const CellList<Dim>& grid, const std::array<int, Dim>& lo,
                          const std::array<int, Dim>& hi) {
  CellList<Dim> window = grid;
  std::array<int, Dim> first{}, count{}; // no cell: no window
  if (hi[0] >= lo[0])
    for (int d = 0; d < Dim; ++d) {
      first[d] = lo[d] - kWindowRings;
      count[d] = hi[d] - lo[d] + 1 + 2 * kWindowRings;
    }
  window.setWindow(first, count); // frees the copied arrays
  return window;
}

template <int Dim>
std::vector<CellList<Dim>> rankWindows(const CellList<Dim>& grid, const std::vector<int>& owner,
                                       int ranks) {
  // Each rank's box of cells, in one pass over the map.
  const std::array<int, Dim>& dims = grid.gridDims();
  std::vector<std::array<int, Dim>> lo(static_cast<std::size_t>(ranks), dims),
      hi(static_cast<std::size_t>(ranks));
  for (auto& h : hi)
    h.fill(-1);
  for (std::size_t c = 0; c < owner.size(); ++c) {
    const int r = owner[c];
    if (r < 0 || r >= ranks) continue;
    std::size_t rest = c;
    for (int d = 0; d < Dim; ++d) {
      const int k = static_cast<int>(rest % static_cast<std::size_t>(dims[d]));
      rest /= static_cast<std::size_t>(dims[d]);
      lo[static_cast<std::size_t>(r)][d] = std::min(lo[static_cast<std::size_t>(r)][d], k);
      hi[static_cast<std::size_t>(r)][d] = std::max(hi[static_cast<std::size_t>(r)][d], k);
    }
  }
  std::vector<CellList<Dim>> windows;
  windows.reserve(static_cast<std::size_t>(ranks));
  for (std::size_t r = 0; r < static_cast<std::size_t>(ranks); ++r)
    windows.push_back(windowOfBox<Dim>(grid, lo[r], hi[r]));
  return windows;
}

template <int Dim>
std::vector<int> ownersInWindow(const std::vector<int>& owner, const CellList<Dim>& window) {
  std::vector<int> mine(window.cellCount());
  for (std::uint32_t c = 0; c < mine.size(); ++c)
    mine[c] = owner[window.globalCell(c)];
  return mine;
}

template std::vector<CellList<2>> rankWindows<2>(const CellList<2>&, const std::vector<int>&, int);
template std::vector<CellList<3>> rankWindows<3>(const CellList<3>&, const std::vector<int>&, int);
template std::vector<int> ownersInWindow<2>(const std::vector<int>&, const CellList<2>&);
template std::vector<int> ownersInWindow<3>(const std::vector<int>&, const CellList<3>&);
template CellList<2> windowOfBox<2>(const CellList<2>&, const std::array<int, 2>&,
                                    const std::array<int, 2>&);
template CellList<3> windowOfBox<3>(const CellList<3>&, const std::array<int, 3>&,
                                    const std::array<int, 3>&);
template void growCellOwners<2>(const std::array<int, 2>&, std::vector<int>&, int);
template void growCellOwners<3>(const std::array<int, 3>&, std::vector<int>&, int);
template std::vector<int> cellOwnersOfPartition<2>(const CellList<2>&, const OccupiedCells<2>&,
                                                   const std::vector<int>&, int);
template std::vector<int> cellOwnersOfPartition<3>(const CellList<3>&, const OccupiedCells<3>&,
                                                   const std::vector<int>&, int);
template std::vector<int> cellOwnersOfRanks<2>(const CellList<2>&,
                                               const std::vector<std::uint32_t>&,
                                               const std::vector<int>&, int);
template std::vector<int> cellOwnersOfRanks<3>(const CellList<3>&,
                                               const std::vector<std::uint32_t>&,
                                               const std::vector<int>&, int);

} // namespace sph
