#pragma once
// The halo of a parallel run (share/docs/parallel.md): at the re-sort, the particles of this
// rank's cells next to another rank's cells are sent to that rank, whose neighbour loops read
// them in [owned, size()) and in its cell list's halo; before each rate evaluation, and after
// the wall pass for the walls' extrapolated state, their current values follow the same way.
// The send lists and the slots are kept for the step, so the refreshes only copy values.
#include "core/ParticleSet.hpp"
#include "neighbours/CellList.hpp"
#include "neighbours/RoleIndex.hpp"
#include "parallel/ByteExchange.hpp"
#include "physics/SoilWaterInterface.hpp"

#include <cstdint>
#include <vector>

namespace sph {

/// For each particle i of [0, n) (sorted by cell), every other rank owning a cell of the
/// 3^Dim cells around i's: i is appended to sendTo[rank], once, in index order (so a cell's
/// particles keep their order). owner: per cell of `cells`, the rank (CellOwners.hpp).
template <int Dim>
void selectHalo(const CellList<Dim>& cells, const std::vector<int>& owner, const Vec<Dim>* x,
                std::size_t n, int me, std::vector<std::vector<std::uint32_t>>& sendTo);

/// selectHalo of the particles [0, n) that `cells` sorted (its build and the reordering by its
/// order), each cell's ranks found from its range of the sort, not from its particles' positions.
template <int Dim>
void selectSortedHalo(const CellList<Dim>& cells, const std::vector<int>& owner, int me,
                      std::vector<std::vector<std::uint32_t>>& sendTo);

/// The bytes one halo copy carries in each of HaloExchange's exchanges: the build (every field
/// of the particle set), a refresh and the walls' refresh (a wall's copy: its state and ghost
/// velocity), in a case with soil (its stress, the walls' bed normals) or without. A rank's
/// exchange sends these times the sizes of its sendTo lists; a case with soil has its own refreshes
/// besides (water at soil, porosity, sub-steps).
struct HaloItemBytes {
  std::size_t build = 0, refresh = 0, walls = 0;
};

template <int Dim>
HaloItemBytes haloItemBytes(bool soil);

template <int Dim>
class HaloExchange {
public:
  using VecD = Vec<Dim>;

  /// After the sort of [0, p.owned): selects, sends every field and appends the halo
  /// received to p and to the cell list's halo. Collective.
  void build(ParticleSet<Dim>& p, CellList<Dim>& cells, const std::vector<int>& owner, int me);
  /// Positions, velocities, densities and pressures of the halo from their owners; soil:
  /// the case has soil, whose pass and the wall pass read the stresses of neighbours too.
  void refresh(ParticleSet<Dim>& p, bool soil = false);
  /// The halo walls' extrapolated state (pressure, density, stress), and by rank in `walls`
  /// their ghost velocity and, unless bedNormal is empty (no friction patch), their bed
  /// normals: one exchange of the walls alone. `walls`: the index of the owned and halo walls
  /// since the last build.
  void refreshWalls(ParticleSet<Dim>& p, const WallIndex& walls,
                    std::vector<VecD>& wallViscousVelocity, std::vector<VecD>& bedNormal);

  /// The water at the halo's soil (after its pass).
  void refreshWaterAtSoil(WaterAtSoil& waterAtSoil, const SoilIndex& soil);
  /// The porosity and the pressure (the pore water's) after the porosity pass.
  void refreshPorosity(ParticleSet<Dim>& p, std::vector<double>& porosity);

  std::size_t sent() const;
  std::size_t received() const { return slot_.size(); }

private:
  /// Packs fields(i, packer) for every list, exchanges, and unpacks into the slots.
  template <class Fields>
  void exchange(Fields&& fields);
  /// exchange() of these lists: the items of each destination, the slots of the received.
  template <class Fields>
  void exchange(Fields&& fields, const std::vector<std::vector<std::uint32_t>>& sendTo,
                const std::vector<std::uint32_t>& slot);

  std::vector<std::vector<std::uint32_t>> sendTo_;
  std::vector<std::uint32_t> slot_; // where received item k lies in the particle set
  // The soil among sendTo_ and slot_, by rank in the soil list (the water at soil's exchange).
  std::vector<std::vector<std::uint32_t>> listedSendTo_;
  std::vector<std::uint32_t> listedSlot_;
  // The walls among sendTo_ and slot_, by particle and by wall rank, listed at the first wall
  // refresh after a build.
  std::vector<std::vector<std::uint32_t>> wallSendTo_, wallRankSendTo_;
  std::vector<std::uint32_t> wallSlot_, wallRankSlot_;
  bool wallsListed_ = false;
  std::vector<VecD> arrived_; // the positions received, before their slots are known
  ByteExchange bytes_;
};

extern template HaloItemBytes haloItemBytes<2>(bool);
extern template HaloItemBytes haloItemBytes<3>(bool);
extern template void selectHalo<2>(const CellList<2>&, const std::vector<int>&, const Vec<2>*,
                                   std::size_t, int, std::vector<std::vector<std::uint32_t>>&);
extern template void selectHalo<3>(const CellList<3>&, const std::vector<int>&, const Vec<3>*,
                                   std::size_t, int, std::vector<std::vector<std::uint32_t>>&);
extern template void selectSortedHalo<2>(const CellList<2>&, const std::vector<int>&, int,
                                         std::vector<std::vector<std::uint32_t>>&);
extern template void selectSortedHalo<3>(const CellList<3>&, const std::vector<int>&, int,
                                         std::vector<std::vector<std::uint32_t>>&);
extern template class HaloExchange<2>;
extern template class HaloExchange<3>;

} // namespace sph
