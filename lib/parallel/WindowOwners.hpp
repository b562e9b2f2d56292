#pragma once
// A rank's part of the owner map, built without the whole map (share/docs/parallel.md, "Who
// owns a cell"): the owner of a cell within `rings` of an occupied one (CellOwners.hpp,
// growCellOwners) depends on the occupied cells within `rings` of it alone (a ring-k cell takes
// the owner of the first ring-(k-1) cell around it in the growth's queue, whose place there
// depends on the cells within k - 1 of that one), so that the growth on any box that holds
// them gives the whole map's owner. Every rank's box of the occupied cells it is to own is
// reduced (2 Dim ints a rank), each rank sends its occupied (cell, owner) pairs to the ranks
// whose boxes come that near, and each grows its window alone.
#include "neighbours/CellList.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace sph {

/// A box of the grid's cell coordinates, [lo, hi] per axis; empty when hi < lo.
template <int Dim>
struct CellBox {
  std::array<int, Dim> lo, hi;
  CellBox() {
    lo.fill(INT32_MAX);
    hi.fill(-1);
  }
  bool empty() const { return hi[0] < lo[0]; }
  void add(const std::array<int, Dim>& k) {
    for (int d = 0; d < Dim; ++d) {
      lo[d] = k[d] < lo[d] ? k[d] : lo[d];
      hi[d] = k[d] > hi[d] ? k[d] : hi[d];
    }
  }
  bool contains(const std::array<int, Dim>& k) const {
    for (int d = 0; d < Dim; ++d)
      if (k[d] < lo[d] || k[d] > hi[d]) return false;
    return true;
  }
  /// The box grown by `rings` cells, clipped to a grid of `dims` cells per axis.
  CellBox grown(int rings, const std::array<int, Dim>& dims) const {
    CellBox g = *this;
    if (empty()) return g;
    for (int d = 0; d < Dim; ++d) {
      g.lo[d] = lo[d] - rings < 0 ? 0 : lo[d] - rings;
      g.hi[d] = hi[d] + rings > dims[d] - 1 ? dims[d] - 1 : hi[d] + rings;
    }
    return g;
  }
};

/// This rank's part of the map: its window (CellOwners.hpp, windowOfBox of its cells' box) with
/// the owner of each cell, and the owners of the cells its particles lie in now (destinations,
/// the box the caller gives) for the migration that follows a new map.
template <int Dim>
struct WindowOwners {
  CellList<Dim> window;
  std::vector<int> owner; // per cell of window
  CellList<Dim> destinations;
  std::vector<int> destinationOwner; // per cell of destinations
};

/// The boxes whose occupied cells a rank needs: those within 2 rings + kWindowRings of the box
/// of the occupied cells it is to own (its cells lie within rings of them, its window
/// kWindowRings further, and their owners depend on the occupied cells `rings` further still),
/// and those within `rings` of its destinations' box.
template <int Dim>
struct NeededBoxes {
  CellBox<Dim> window, destinations;
  bool need(const std::array<int, Dim>& k) const {
    return window.contains(k) || destinations.contains(k);
  }
};
template <int Dim>
NeededBoxes<Dim> neededBoxes(const std::array<int, Dim>& gridDims, const CellBox<Dim>& occupied,
                             const CellBox<Dim>& destinations, int rings);

/// The part of the map of rank `me` from the occupied pairs it received (cell by the grid's
/// index, owner; flat, a cell's first pair deciding), every pair within its neededBoxes among
/// them: occupied, the box of the occupied cells it is to own; destinations, the box of the
/// cells its particles lie in. MPI-free: a test simulates each rank with it.
template <int Dim>
WindowOwners<Dim> windowOwnersOfPairs(const CellList<Dim>& grid, const std::vector<int>& pairs,
                                      const CellBox<Dim>& occupied,
                                      const CellBox<Dim>& destinations, int rings, int me);

/// The map of a run, bounded by the window, at the start and at each rebalance: every rank's
/// occupied cells `cells` (grid indices) with the owner each is to have (`ownerOfCell`,
/// parallel), a cell that several ranks pass taking the lowest one's owner, grown by `rings`;
/// the owners those of cellOwnersOfRanks, the window that of rankWindows. destinations: the box
/// of the cells this rank's particles lie in. Collective.
template <int Dim>
WindowOwners<Dim> windowOwnersOfRanks(const CellList<Dim>& grid,
                                      const std::vector<std::uint32_t>& cells,
                                      const std::vector<int>& ownerOfCell, int rings,
                                      const CellBox<Dim>& destinations);

/// The map at the start of a run: every rank owns the cells its particles lie in (a cell held by
/// several ranks goes to the lowest), its destinations the box of those cells. Collective.
template <int Dim>
WindowOwners<Dim> windowOwnersOfRun(const CellList<Dim>& grid, const std::vector<Vec<Dim>>& x,
                                    std::size_t owned);

/// The box of a window's cells, in the grid's coordinates.
template <int Dim>
CellBox<Dim> boxOfWindow(const CellList<Dim>& window);

} // namespace sph
