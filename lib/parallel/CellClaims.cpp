#include "parallel/CellClaims.hpp"

#include "parallel/CellBlock.hpp"
#include "parallel/CellOwners.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cstring>
#include <mpi.h>
#include <utility>

namespace sph {

namespace {

template <int Dim>
void extendBox(std::array<int, Dim>& lo, std::array<int, Dim>& hi, const std::array<int, Dim>& k) {
  for (int d = 0; d < Dim; ++d) {
    lo[d] = std::min(lo[d], k[d]);
    hi[d] = std::max(hi[d], k[d]);
  }
}

template <int Dim>
bool sameWindow(const CellList<Dim>& a, const CellList<Dim>& b) {
  return a.windowFirst() == b.windowFirst() && a.dims() == b.dims();
}

} // namespace

template <int Dim>
void CellClaims<Dim>::collect(const CellList<Dim>& window, const std::vector<int>& owner,
                              std::uint32_t c, int me) {
  const int claimant = owner[c] >= 0 ? owner[c] : me;
  // The block lies in the window where it lies in the grid (kWindowRings): clipped to it.
  const std::array<int, Dim>& dims = window.dims();
  forEachCellOfBlock<Dim>(dims, cellCoords<Dim>(dims, c), [&](std::uint32_t n) {
    if (owner[n] >= 0) return;
    claims_.push_back(window.globalCell(n));
    claims_.push_back(static_cast<std::uint32_t>(claimant));
  });
}

template <int Dim>
ClaimRound CellClaims<Dim>::settle(CellList<Dim>& window, std::vector<int>& owner, int me) {
  const int ranks = bytes_.ranks();
  const std::array<int, Dim>& gridDims = window.gridDims();
  // This rank's cells and their box.
  std::array<int, Dim> lo, hi;
  lo.fill(INT_MAX);
  hi.fill(-1);
  std::vector<std::uint32_t>& myCells = myCells_;
  myCells.clear();
  for (std::uint32_t c = 0; c < window.cellCount(); ++c) {
    if (owner[c] != me) continue;
    myCells.push_back(window.globalCell(c));
    extendBox<Dim>(lo, hi, cellCoords<Dim>(gridDims, myCells.back()));
  }
  // This rank's claims, a cell once (its lowest claimant), after its box.
  std::vector<std::pair<std::uint32_t, int>>& pairs = pairs_;
  pairs.clear();
  for (std::size_t k = 0; k < claims_.size(); k += 2)
    pairs.emplace_back(claims_[k], static_cast<int>(claims_[k + 1]));
  claims_.clear();
  const auto byCell = [](const auto& a, const auto& b) { return a.first == b.first; };
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end(), byCell), pairs.end());
  mine_.assign(lo.begin(), lo.end());
  mine_.insert(mine_.end(), hi.begin(), hi.end());
  for (const auto& [cell, claimant] : pairs) {
    mine_.push_back(static_cast<int>(cell));
    mine_.push_back(claimant);
  }

  // Every rank's, by rank.
  counts_.resize(static_cast<std::size_t>(ranks));
  at_.resize(static_cast<std::size_t>(ranks));
  const int n = static_cast<int>(mine_.size());
  MPI_Allgather(&n, 1, MPI_INT, counts_.data(), 1, MPI_INT, MPI_COMM_WORLD);
  int total = 0;
  for (std::size_t r = 0; r < counts_.size(); ++r) {
    at_[r] = total;
    total += counts_[r];
  }
  all_.resize(static_cast<std::size_t>(total));
  MPI_Allgatherv(mine_.data(), n, MPI_INT, all_.data(), counts_.data(), at_.data(), MPI_INT,
                 MPI_COMM_WORLD);

  // The same on every rank: each claimed cell to its lowest claimant, each rank's box grown by
  // the cells it won.
  std::vector<std::array<int, Dim>>&boxLo = boxLo_, &boxHi = boxHi_, &newLo = newLo_,
                              &newHi = newHi_;
  boxLo.resize(static_cast<std::size_t>(ranks));
  boxHi.resize(static_cast<std::size_t>(ranks));
  pairs.clear();
  for (std::size_t r = 0; r < counts_.size(); ++r) {
    const int* from = all_.data() + at_[r];
    std::copy(from, from + Dim, boxLo[r].begin());
    std::copy(from + Dim, from + 2 * Dim, boxHi[r].begin());
    for (int k = 2 * Dim; k < counts_[r]; k += 2)
      pairs.emplace_back(static_cast<std::uint32_t>(from[k]), from[k + 1]);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end(), byCell), pairs.end());
  newLo = boxLo;
  newHi = boxHi;
  for (const auto& [cell, winner] : pairs)
    extendBox<Dim>(newLo[static_cast<std::size_t>(winner)], newHi[static_cast<std::size_t>(winner)],
                   cellCoords<Dim>(gridDims, cell));
  // The windows of the ranks whose box grew, before and after.
  std::vector<CellList<Dim>>&before = before_, &after = after_;
  std::vector<char>& grows = grows_;
  before.resize(static_cast<std::size_t>(ranks), window);
  after.resize(static_cast<std::size_t>(ranks), window);
  grows.assign(static_cast<std::size_t>(ranks), 0);
  bool anyGrows = false;
  for (std::size_t r = 0; r < grows.size(); ++r) {
    if (newLo[r] == boxLo[r] && newHi[r] == boxHi[r]) continue;
    before[r] = windowOfBox<Dim>(window, boxLo[r], boxHi[r]);
    after[r] = windowOfBox<Dim>(window, newLo[r], newHi[r]);
    grows[r] = !sameWindow(before[r], after[r]);
    anyGrows = anyGrows || grows[r];
  }

  // This rank's window and owners: the old ones copied into a grown window, the won cells set.
  ClaimRound round;
  round.claimed = pairs.size();
  round.grew = grows[static_cast<std::size_t>(me)] != 0;
  if (round.grew) {
    const CellList<Dim>& grown = after[static_cast<std::size_t>(me)];
    std::vector<int> grownOwner(grown.cellCount(), -1);
    for (std::uint32_t c = 0; c < window.cellCount(); ++c)
      grownOwner[grown.localCell(window.globalCell(c))] = owner[c];
    window = grown;
    owner.swap(grownOwner);
  }
  for (const auto& [cell, winner] : pairs) {
    const std::uint32_t c = window.localCell(cell);
    if (c != CellList<Dim>::kNoCell) owner[c] = winner;
  }
  if (!anyGrows) return round;

  // A grown window's added cells that other ranks own: each sends its own.
  bytes_.exchange([&](int r) {
    const std::size_t dest = static_cast<std::size_t>(r);
    if (r == me || !grows[dest]) return;
    for (const std::uint32_t g : myCells) {
      if (after[dest].localCell(g) == CellList<Dim>::kNoCell ||
          before[dest].localCell(g) != CellList<Dim>::kNoCell)
        continue;
      const std::size_t end = bytes_.send.size();
      bytes_.send.resize(end + sizeof g);
      std::memcpy(bytes_.send.data() + end, &g, sizeof g);
    }
  });
  const char* from = bytes_.recv.data();
  for (int r = 0; r < ranks; ++r)
    for (std::size_t k = 0; k < bytes_.receivedFrom(r) / sizeof(std::uint32_t); ++k) {
      std::uint32_t g;
      std::memcpy(&g, from, sizeof g);
      from += sizeof g;
      owner[window.localCell(g)] = r; // in the added part, by the sender's test
    }
  return round;
}

template class CellClaims<2>;
template class CellClaims<3>;

} // namespace sph
