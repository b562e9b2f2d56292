#include "parallel/WindowOwners.hpp"

#include "parallel/CellBlock.hpp"
#include "parallel/CellOwners.hpp"
#include "parallel/RankReductions.hpp"

#include <algorithm>
#include <mpi.h>

namespace sph {

namespace {

/// A window of grid over box (the cells of the box, no arrays).
template <int Dim>
CellList<Dim> windowOver(const CellList<Dim>& grid, const CellBox<Dim>& box) {
  CellList<Dim> w = grid;
  std::array<int, Dim> first{}, count{};
  if (!box.empty())
    for (int d = 0; d < Dim; ++d) {
      first[d] = box.lo[d];
      count[d] = box.hi[d] - box.lo[d] + 1;
    }
  w.setWindow(first, count);
  return w;
}

/// The owners on the cells of box from the pairs that lie in it, grown by rings: the whole
/// map's on the cells within `rings` of none of the box's sides that the grid's do not clip.
template <int Dim>
std::vector<int> grownOnBox(const CellList<Dim>& box, const std::vector<int>& pairs, int rings) {
  std::vector<int> owner(box.cellCount(), -1);
  for (std::size_t k = 0; k + 1 < pairs.size(); k += 2) {
    const std::uint32_t c = box.localCell(static_cast<std::uint32_t>(pairs[k]));
    if (c != CellList<Dim>::kNoCell && owner[c] < 0) owner[c] = pairs[k + 1];
  }
  growCellOwners<Dim>(box.dims(), owner, rings);
  return owner;
}

/// The owners of part's cells (a window inside box) from those of box's.
template <int Dim>
std::vector<int> ownersOfPart(const CellList<Dim>& box, const std::vector<int>& owner,
                              const CellList<Dim>& part) {
  std::vector<int> mine(part.cellCount());
  for (std::uint32_t c = 0; c < mine.size(); ++c)
    mine[c] = owner[box.localCell(part.globalCell(c))];
  return mine;
}

} // namespace

template <int Dim>
CellBox<Dim> boxOfWindow(const CellList<Dim>& window) {
  CellBox<Dim> box;
  if (window.cellCount() == 0) return box;
  for (int d = 0; d < Dim; ++d) {
    box.lo[d] = window.windowFirst()[d];
    box.hi[d] = window.windowFirst()[d] + window.dims()[d] - 1;
  }
  return box;
}

template <int Dim>
NeededBoxes<Dim> neededBoxes(const std::array<int, Dim>& gridDims, const CellBox<Dim>& occupied,
                             const CellBox<Dim>& destinations, int rings) {
  return {occupied.grown(2 * rings + kWindowRings, gridDims), destinations.grown(rings, gridDims)};
}

template <int Dim>
WindowOwners<Dim> windowOwnersOfPairs(const CellList<Dim>& grid, const std::vector<int>& pairs,
                                      const CellBox<Dim>& occupied,
                                      const CellBox<Dim>& destinations, int rings, int me) {
  const std::array<int, Dim>& dims = grid.gridDims();
  const NeededBoxes<Dim> needed = neededBoxes<Dim>(dims, occupied, destinations, rings);
  WindowOwners<Dim> out;
  // The window: the box of this rank's cells, all within rings of its occupied ones.
  const CellList<Dim> around = windowOver<Dim>(grid, needed.window);
  const std::vector<int> aroundOwner = grownOnBox<Dim>(around, pairs, rings);
  const CellList<Dim> candidates = windowOver<Dim>(grid, occupied.grown(rings, dims));
  CellBox<Dim> mine;
  for (std::uint32_t c = 0; c < candidates.cellCount(); ++c) {
    const std::uint32_t g = candidates.globalCell(c);
    if (aroundOwner[around.localCell(g)] == me) mine.add(cellCoords<Dim>(dims, g));
  }
  out.window = windowOfBox<Dim>(grid, mine.lo, mine.hi);
  out.owner = ownersOfPart<Dim>(around, aroundOwner, out.window);
  // The destinations: the owners of the cells the particles lie in.
  const CellList<Dim> near = windowOver<Dim>(grid, needed.destinations);
  out.destinations = windowOver<Dim>(grid, destinations);
  out.destinationOwner =
      ownersOfPart<Dim>(near, grownOnBox<Dim>(near, pairs, rings), out.destinations);
  return out;
}

template <int Dim>
WindowOwners<Dim> windowOwnersOfRanks(const CellList<Dim>& grid,
                                      const std::vector<std::uint32_t>& cells,
                                      const std::vector<int>& ownerOfCell, int rings,
                                      const CellBox<Dim>& destinations) {
  const int ranks = worldRanks(), me = worldRank();
  const std::size_t R = static_cast<std::size_t>(ranks);
  const std::array<int, Dim>& dims = grid.gridDims();
  // Every rank's box of the occupied cells it is to own, in one reduction of the least lo and
  // -hi; every rank's destinations' box gathered.
  std::vector<int> bounds(2 * Dim * R, INT32_MAX);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const std::array<int, Dim> c = cellCoords<Dim>(dims, cells[k]);
    int* b = &bounds[2 * Dim * static_cast<std::size_t>(ownerOfCell[k])];
    for (int d = 0; d < Dim; ++d) {
      b[d] = std::min(b[d], c[d]);
      b[Dim + d] = std::min(b[Dim + d], -c[d]);
    }
  }
  MPI_Allreduce(MPI_IN_PLACE, bounds.data(), static_cast<int>(bounds.size()), MPI_INT, MPI_MIN,
                MPI_COMM_WORLD);
  std::vector<int> myDestinations(2 * Dim), allDestinations(2 * Dim * R);
  for (int d = 0; d < Dim; ++d) {
    myDestinations[d] = destinations.lo[d];
    myDestinations[Dim + d] = destinations.hi[d];
  }
  MPI_Allgather(myDestinations.data(), 2 * Dim, MPI_INT, allDestinations.data(), 2 * Dim, MPI_INT,
                MPI_COMM_WORLD);
  std::vector<NeededBoxes<Dim>> needed(R);
  CellBox<Dim> myOccupied;
  for (std::size_t r = 0; r < R; ++r) {
    CellBox<Dim> occupied, dest;
    if (bounds[2 * Dim * r] != INT32_MAX)
      for (int d = 0; d < Dim; ++d) {
        occupied.lo[d] = bounds[2 * Dim * r + d];
        occupied.hi[d] = -bounds[2 * Dim * r + Dim + d];
      }
    for (int d = 0; d < Dim; ++d) {
      dest.lo[d] = allDestinations[2 * Dim * r + d];
      dest.hi[d] = allDestinations[2 * Dim * r + Dim + d];
    }
    needed[r] = neededBoxes<Dim>(dims, occupied, dest, rings);
    if (static_cast<int>(r) == me) myOccupied = occupied;
  }
  // The pairs, to the ranks that need them (all-to-all with counts), received by source rank:
  // the lowest rank passing a cell first.
  std::vector<std::vector<int>> sendTo(R);
  for (std::size_t k = 0; k < cells.size(); ++k) {
    const std::array<int, Dim> c = cellCoords<Dim>(dims, cells[k]);
    for (std::size_t r = 0; r < R; ++r)
      if (needed[r].need(c)) {
        sendTo[r].push_back(static_cast<int>(cells[k]));
        sendTo[r].push_back(ownerOfCell[k]);
      }
  }
  std::vector<int> sendCount(R), sendAt(R), recvCount(R), recvAt(R), send;
  for (std::size_t r = 0; r < R; ++r) {
    sendAt[r] = static_cast<int>(send.size());
    sendCount[r] = static_cast<int>(sendTo[r].size());
    send.insert(send.end(), sendTo[r].begin(), sendTo[r].end());
    std::vector<int>().swap(sendTo[r]);
  }
  MPI_Alltoall(sendCount.data(), 1, MPI_INT, recvCount.data(), 1, MPI_INT, MPI_COMM_WORLD);
  int total = 0;
  for (std::size_t r = 0; r < R; ++r) {
    recvAt[r] = total;
    total += recvCount[r];
  }
  std::vector<int> pairs(static_cast<std::size_t>(total));
  MPI_Alltoallv(send.data(), sendCount.data(), sendAt.data(), MPI_INT, pairs.data(),
                recvCount.data(), recvAt.data(), MPI_INT, MPI_COMM_WORLD);
  return windowOwnersOfPairs<Dim>(grid, pairs, myOccupied, destinations, rings, me);
}

template <int Dim>
WindowOwners<Dim> windowOwnersOfRun(const CellList<Dim>& grid, const std::vector<Vec<Dim>>& x,
                                    std::size_t owned) {
  // This rank's occupied cells, each once.
  std::vector<std::uint32_t> mine;
  mine.reserve(owned);
  for (std::size_t i = 0; i < owned; ++i)
    mine.push_back(grid.globalCellOf(x[i]));
  std::sort(mine.begin(), mine.end());
  mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
  CellBox<Dim> destinations;
  for (const std::uint32_t c : mine)
    destinations.add(cellCoords<Dim>(grid.gridDims(), c));
  return windowOwnersOfRanks<Dim>(grid, mine, std::vector<int>(mine.size(), worldRank()),
                                  kOwnerMarginRings, destinations);
}

#define SPH_WINDOW_OWNERS(Dim)                                                                     \
  template CellBox<Dim> boxOfWindow<Dim>(const CellList<Dim>&);                                    \
  template NeededBoxes<Dim> neededBoxes<Dim>(const std::array<int, Dim>&, const CellBox<Dim>&,     \
                                             const CellBox<Dim>&, int);                            \
  template WindowOwners<Dim> windowOwnersOfPairs<Dim>(                                             \
      const CellList<Dim>&, const std::vector<int>&, const CellBox<Dim>&, const CellBox<Dim>&,     \
      int, int);                                                                                   \
  template WindowOwners<Dim> windowOwnersOfRanks<Dim>(                                             \
      const CellList<Dim>&, const std::vector<std::uint32_t>&, const std::vector<int>&, int,       \
      const CellBox<Dim>&);                                                                        \
  template WindowOwners<Dim> windowOwnersOfRun<Dim>(const CellList<Dim>&,                          \
                                                    const std::vector<Vec<Dim>>&, std::size_t);
SPH_WINDOW_OWNERS(2)
SPH_WINDOW_OWNERS(3)
#undef SPH_WINDOW_OWNERS

} // namespace sph
