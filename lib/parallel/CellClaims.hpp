#pragma once
// The cells a parallel run's ranks claim as their particles move (share/docs/parallel.md, "Who
// owns a cell"). The owner map gives owners to the occupied cells and a margin of rings around
// them (CellOwners.hpp, kOwnerMarginRings), the cells beyond none. A particle that has left its
// cell of the last sort may have an unowned cell in its new cell's 3^Dim block; the migration
// then claims the block's unowned cells for the rank that owns the particle's cell (the rank the
// migration takes it to), so that before the next step every particle's block is owned again
// and no particle can reach an unowned cell in a step. Every rank's claims are gathered, a cell
// claimed by several ranks going to the lowest, every rank sets the owners in its window, and a
// rank whose cells' box grows grows its window, the ranks owning cells in the part it adds
// sending it their owners.
#include "neighbours/CellList.hpp"
#include "parallel/ByteExchange.hpp"

#include <array>
#include <cstdint>
#include <utility>
#include <vector>

namespace sph {

/// A claim round's outcome on this rank.
struct ClaimRound {
  std::size_t claimed = 0; // the cells given owners, over all ranks
  bool grew = false;       // this rank's window grew (its arrays to size anew)
};

template <int Dim>
class CellClaims {
public:
  /// Adds the claims of a particle in the window's cell c: the unowned cells of c's 3^Dim block
  /// (c among them) for owner[c] (for me when c is unowned). c is a moved particle's cell, within
  /// a cell of one of this rank's (the migration's check), so its block lies in the window
  /// wherever it lies in the grid (kWindowRings) and the window's owners there are the map's.
  void collect(const CellList<Dim>& window, const std::vector<int>& owner, std::uint32_t c, int me);
  bool pending() const { return !claims_.empty(); }
  void clear() { claims_.clear(); }

  /// The round, on every rank when any has claims (collective): the claims and every rank's box
  /// of cells gathered; each claimed cell to its lowest claimant; window and owner (per cell of
  /// window, this rank's) updated, the window grown to the box of this rank's cells and
  /// kWindowRings where they grew (its arrays freed: the caller's cell list takes the new
  /// window), the owners of the cells it adds sent by the ranks that own them. Clears the claims.
  ClaimRound settle(CellList<Dim>& window, std::vector<int>& owner, int me);

private:
  std::vector<std::uint32_t> claims_; // pairs: the grid's index of a cell, its claimant
  // A round's scratch, kept: a round allocates only the owners of a grown window.
  std::vector<int> counts_, at_, mine_, all_;
  std::vector<std::uint32_t> myCells_;
  std::vector<std::pair<std::uint32_t, int>> pairs_;
  std::vector<std::array<int, Dim>> boxLo_, boxHi_, newLo_, newHi_;
  std::vector<CellList<Dim>> before_, after_;
  std::vector<char> grows_;
  ByteExchange bytes_;
};

extern template class CellClaims<2>;
extern template class CellClaims<3>;

} // namespace sph
