#include "parallel/HaloExchange.hpp"

#include "parallel/FieldPacking.hpp"

#include <algorithm>
#include <array>
#include <type_traits>

namespace sph {

namespace {

// The fields of each refresh, named once for the exchanges and for haloItemBytes. soil: the
// case has soil, whose pass reads a neighbour's stress; bedNormal: empty without friction beds.
template <int Dim, class F>
void refreshedFields(ParticleSet<Dim>& p, bool soil, F&& f) {
  f(p.position);
  f(p.velocity);
  f(p.density);
  f(p.pressure);
  if (soil) f(p.stress);
}

// The walls' refresh: their extrapolated state, by particle, and the walls' own arrays, by
// wall rank (neighbours/RoleIndex.hpp).
template <int Dim, class F>
void wallStateFields(ParticleSet<Dim>& p, F&& f) {
  f(p.pressure);
  f(p.density);
  f(p.stress);
}

template <int Dim, class F>
void wallArrays(std::vector<Vec<Dim>>& wallViscousVelocity, std::vector<Vec<Dim>>& bedNormal,
                F&& f) {
  f(wallViscousVelocity);
  if (!bedNormal.empty()) f(bedNormal);
}

/// The listed particles (the soil's, the walls') among each destination's items and among the
/// received slots, by their rank in `list`, in their order (a source sends them in the order of
/// its items, and the halo copies keep their role).
template <Role R>
void listedItems(const RoleIndex<R>& list, const std::vector<std::vector<std::uint32_t>>& sendTo,
                 const std::vector<std::uint32_t>& slot,
                 std::vector<std::vector<std::uint32_t>>& listedSendTo,
                 std::vector<std::uint32_t>& listedSlot) {
  listedSendTo.resize(sendTo.size());
  for (std::size_t r = 0; r < sendTo.size(); ++r) {
    listedSendTo[r].clear();
    for (const std::uint32_t i : sendTo[r])
      if (list.rank[i] != RoleIndex<R>::kNotListed) listedSendTo[r].push_back(list.rank[i]);
  }
  listedSlot.clear();
  for (const std::uint32_t i : slot)
    if (list.rank[i] != RoleIndex<R>::kNotListed) listedSlot.push_back(list.rank[i]);
}

/// The bytes one item takes in the packed exchange of fields(f) (FieldPacking.hpp packs each
/// element whole).
template <class Fields>
std::size_t bytesPerItem(Fields&& fields) {
  std::size_t bytes = 0;
  fields([&](auto& field) {
    bytes += sizeof(typename std::remove_reference_t<decltype(field)>::value_type);
  });
  return bytes;
}

} // namespace

template <int Dim>
HaloItemBytes haloItemBytes(bool soil) {
  ParticleSet<Dim> p;
  std::vector<Vec<Dim>> wallViscousVelocity, bedNormal(soil ? 1 : 0);
  HaloItemBytes b;
  b.build =
      bytesPerItem([&](auto&& f) { p.forEachField([&](const char*, auto& field) { f(field); }); });
  b.refresh = bytesPerItem([&](auto&& f) { refreshedFields(p, soil, f); });
  b.walls = bytesPerItem([&](auto&& f) { wallStateFields(p, f); }) +
            bytesPerItem([&](auto&& f) { wallArrays(wallViscousVelocity, bedNormal, f); });
  return b;
}

namespace {

/// The other ranks owning a cell of the 3^Dim block of cell c, each once, in the order the
/// block's cells come: their count, the ranks in around[0, count).
template <int Dim>
int ranksAround(const CellList<Dim>& cells, const std::vector<int>& owner, int me, std::uint32_t c,
                std::array<int, 27>& around) {
  int count = 0;
  cells.forEachNeighbourCell(c, [&](std::uint32_t cell) {
    const int r = owner[cell];
    if (r == me || r < 0) return;
    if (std::find(around.begin(), around.begin() + count, r) == around.begin() + count)
      around[static_cast<std::size_t>(count++)] = r;
  });
  return count;
}

/// Appends particles [begin, end) to the lists of the ranks in around[0, count).
void appendToRanks(const std::array<int, 27>& around, int count, std::uint32_t begin,
                   std::uint32_t end, std::vector<std::vector<std::uint32_t>>& sendTo) {
  for (int k = 0; k < count; ++k) {
    auto& list = sendTo[static_cast<std::size_t>(around[static_cast<std::size_t>(k)])];
    for (std::uint32_t i = begin; i < end; ++i)
      list.push_back(i);
  }
}

} // namespace

template <int Dim>
void selectHalo(const CellList<Dim>& cells, const std::vector<int>& owner, const Vec<Dim>* x,
                std::size_t n, int me, std::vector<std::vector<std::uint32_t>>& sendTo) {
  for (auto& list : sendTo)
    list.clear();
  // The ranks around a cell, found once for the run of its particles (sorted by cell).
  std::array<int, 27> around{};
  int count = 0;
  std::uint32_t lastCell = UINT32_MAX;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t c = cells.cellOf(x[i]);
    if (c != lastCell) {
      lastCell = c;
      count = ranksAround(cells, owner, me, c, around);
    }
    appendToRanks(around, count, static_cast<std::uint32_t>(i), static_cast<std::uint32_t>(i + 1),
                  sendTo);
  }
}

template <int Dim>
void selectSortedHalo(const CellList<Dim>& cells, const std::vector<int>& owner, int me,
                      std::vector<std::vector<std::uint32_t>>& sendTo) {
  for (auto& list : sendTo)
    list.clear();
  std::array<int, 27> around{};
  cells.forEachOccupiedCell([&](std::uint32_t c, std::uint32_t begin, std::uint32_t end) {
    appendToRanks(around, ranksAround(cells, owner, me, c, around), begin, end, sendTo);
  });
}

template <int Dim>
std::size_t HaloExchange<Dim>::sent() const {
  std::size_t n = 0;
  for (const auto& list : sendTo_)
    n += list.size();
  return n;
}

template <int Dim>
template <class Fields>
void HaloExchange<Dim>::exchange(Fields&& fields) {
  exchange(fields, sendTo_, slot_);
}

template <int Dim>
template <class Fields>
void HaloExchange<Dim>::exchange(Fields&& fields,
                                 const std::vector<std::vector<std::uint32_t>>& sendTo,
                                 const std::vector<std::uint32_t>& slot) {
  bytes_.exchange([&](int r) {
    const auto& items = sendTo[static_cast<std::size_t>(r)];
    fields([&](auto& field) { packItems(field, items, bytes_.send); });
  });
  // Every source's items in rank order: the slots of received items 0, 1, ...
  const char* from = bytes_.recv.data();
  std::size_t k = 0;
  for (int r = 0; r < bytes_.ranks(); ++r) {
    const std::size_t count = bytes_.receivedFrom(r) / bytesPerItem(fields);
    fields([&](auto& field) { from = unpackItems(from, count, slot.data() + k, field); });
    k += count;
  }
}

template <int Dim>
void HaloExchange<Dim>::build(ParticleSet<Dim>& p, CellList<Dim>& cells,
                              const std::vector<int>& owner, int me) {
  sendTo_.resize(static_cast<std::size_t>(bytes_.ranks()));
  selectSortedHalo<Dim>(cells, owner, me, sendTo_);
  wallsListed_ = false;
  // Every field goes; the positions first land in arrived_, whose cells give the slots.
  bytes_.exchange([&](int r) {
    const auto& items = sendTo_[static_cast<std::size_t>(r)];
    p.forEachField([&](const char*, auto& field) { packItems(field, items, bytes_.send); });
  });
  const std::size_t itemBytes = haloItemBytes<Dim>(false).build;
  const std::size_t total = bytes_.recv.size() / itemBytes, owned = p.owned;
  arrived_.resize(total);
  const char* from = bytes_.recv.data();
  std::size_t k = 0;
  for (int r = 0; r < bytes_.ranks(); ++r) { // position is the first field of each source
    const std::size_t count = bytes_.receivedFrom(r) / itemBytes;
    unpackRange(from, count, k, arrived_);
    from += bytes_.receivedFrom(r);
    k += count;
  }
  cells.buildHalo(arrived_.data(), total, owned, slot_);
  p.resize(owned + total);
  p.owned = owned;
  from = bytes_.recv.data();
  k = 0;
  for (int r = 0; r < bytes_.ranks(); ++r) {
    const std::size_t count = bytes_.receivedFrom(r) / itemBytes;
    p.forEachField([&](const char*, auto& field) {
      from = unpackItems(from, count, slot_.data() + k, field);
    });
    k += count;
  }
}

template <int Dim>
void HaloExchange<Dim>::refresh(ParticleSet<Dim>& p, bool soil) {
  exchange([&](auto&& f) { refreshedFields(p, soil, f); });
}

template <int Dim>
void HaloExchange<Dim>::refreshWalls(ParticleSet<Dim>& p, const WallIndex& walls,
                                     std::vector<VecD>& wallViscousVelocity,
                                     std::vector<VecD>& bedNormal) {
  // The wall pass writes the walls' entries alone, so the walls alone go, in one exchange:
  // their state by particle, their arrays by wall rank. The lists are the build's walls
  // (the wall index is rebuilt after each build, and the same until the next).
  if (!wallsListed_) {
    wallSendTo_.resize(sendTo_.size());
    for (std::size_t r = 0; r < sendTo_.size(); ++r) {
      wallSendTo_[r].clear();
      for (const std::uint32_t i : sendTo_[r])
        if (walls.rank[i] != WallIndex::kNotListed) wallSendTo_[r].push_back(i);
    }
    wallSlot_.clear();
    for (const std::uint32_t i : slot_)
      if (walls.rank[i] != WallIndex::kNotListed) wallSlot_.push_back(i);
    listedItems(walls, sendTo_, slot_, wallRankSendTo_, wallRankSlot_);
    wallsListed_ = true;
  }
  const auto state = [&](auto&& f) { wallStateFields(p, f); };
  const auto arrays = [&](auto&& f) { wallArrays(wallViscousVelocity, bedNormal, f); };
  bytes_.exchange([&](int r) {
    const auto k = static_cast<std::size_t>(r);
    state([&](auto& field) { packItems(field, wallSendTo_[k], bytes_.send); });
    arrays([&](auto& field) { packItems(field, wallRankSendTo_[k], bytes_.send); });
  });
  const std::size_t itemBytes = bytesPerItem(state) + bytesPerItem(arrays);
  const char* from = bytes_.recv.data();
  std::size_t k = 0;
  for (int r = 0; r < bytes_.ranks(); ++r) {
    const std::size_t count = bytes_.receivedFrom(r) / itemBytes;
    state([&](auto& field) { from = unpackItems(from, count, wallSlot_.data() + k, field); });
    arrays([&](auto& field) { from = unpackItems(from, count, wallRankSlot_.data() + k, field); });
    k += count;
  }
}

template <int Dim>
void HaloExchange<Dim>::refreshWaterAtSoil(WaterAtSoil& waterAtSoil, const SoilIndex& soil) {
  listedItems(soil, sendTo_, slot_, listedSendTo_, listedSlot_); // by soil rank
  exchange(
      [&](auto&& f) {
        f(waterAtSoil.pressure);
        f(waterAtSoil.density);
      },
      listedSendTo_, listedSlot_);
}

template <int Dim>
void HaloExchange<Dim>::refreshPorosity(ParticleSet<Dim>& p, std::vector<double>& porosity) {
  exchange([&](auto&& f) {
    f(porosity);
    f(p.pressure);
  });
}

template HaloItemBytes haloItemBytes<2>(bool);
template HaloItemBytes haloItemBytes<3>(bool);
template void selectHalo<2>(const CellList<2>&, const std::vector<int>&, const Vec<2>*, std::size_t,
                            int, std::vector<std::vector<std::uint32_t>>&);
template void selectHalo<3>(const CellList<3>&, const std::vector<int>&, const Vec<3>*, std::size_t,
                            int, std::vector<std::vector<std::uint32_t>>&);
template void selectSortedHalo<2>(const CellList<2>&, const std::vector<int>&, int,
                                  std::vector<std::vector<std::uint32_t>>&);
template void selectSortedHalo<3>(const CellList<3>&, const std::vector<int>&, int,
                                  std::vector<std::vector<std::uint32_t>>&);
template class HaloExchange<2>;
template class HaloExchange<3>;

} // namespace sph
