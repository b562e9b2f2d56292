#include "parallel/ParticleMigration.hpp"

#include "parallel/FieldPacking.hpp"
#include "solver/CarriedFields.hpp"

#include <algorithm>

namespace sph {

namespace {

/// Every source's items of an exchange (itemBytes each, the sources in rank order) into the
/// arrays of fields(f), from index `at` on.
template <class Fields>
void unpackAppended(const ByteExchange& bytes, std::size_t itemBytes, std::size_t at,
                    Fields&& fields) {
  const char* from = bytes.recv.data();
  for (int r = 0; r < bytes.ranks(); ++r) {
    const std::size_t count = bytes.receivedFrom(r) / itemBytes;
    fields([&](auto& v) { from = unpackRange(from, count, at, v); });
    at += count;
  }
}

} // namespace

template <int Dim>
std::size_t
selectLeavers(const CellList<Dim>& cells, const std::vector<int>& owner, const Vec<Dim>* x,
              std::size_t n, int me, std::vector<std::vector<std::uint32_t>>& sendTo,
              std::vector<std::uint8_t>& keep, const std::vector<std::uint32_t>* moved) {
  for (auto& list : sendTo)
    list.clear();
  keep.assign(n, 1);
  std::size_t leaving = 0;
  const auto test = [&](std::size_t i) {
    const int r = owner[cells.cellOf(x[i])];
    if (r == me) return;
    sendTo[static_cast<std::size_t>(r)].push_back(static_cast<std::uint32_t>(i));
    keep[i] = 0;
    ++leaving;
  };
  if (moved) {
    for (const std::uint32_t i : *moved)
      test(i);
  } else {
    for (std::size_t i = 0; i < n; ++i)
      test(i);
  }
  return leaving;
}

void stableOrderByKey(const std::vector<std::uint32_t>& key, std::size_t keyCount,
                      std::vector<std::uint32_t>& count, std::vector<std::uint32_t>& order) {
  const std::size_t n = key.size();
  count.assign(keyCount + 1, 0u);
  order.resize(n);
  for (const std::uint32_t k : key)
    ++count[k + 1];
  for (std::size_t c = 1; c <= keyCount; ++c)
    count[c] += count[c - 1];
  for (std::size_t i = 0; i < n; ++i)
    order[count[key[i]]++] = static_cast<std::uint32_t>(i);
}

template <int Dim>
void ParticleMigration<Dim>::migrate(ParticleSet<Dim>& p, IntegratorState<Dim>& s,
                                     std::vector<VecD>* wallAccel, IntegratorType integrator,
                                     const CellList<Dim>& destinations,
                                     const std::vector<int>& owner, const CellList<Dim>& window,
                                     int me, std::vector<std::uint32_t>& key,
                                     const std::vector<std::uint32_t>* moved) {
  const auto carried = [&](auto&& f) {
    forEachCarriedField<Dim>(p, s, wallAccel, integrator, [&](const char*, auto& v) { f(v); });
    f(key);
  };
  // The soil's arrays, by soil rank (neighbours/RoleIndex.hpp): a second exchange, whose
  // receiver finds the soil among the particles it received by their roles.
  const auto soilCarried = [&](auto&& f) {
    forEachSoilCarriedField<Dim>(s, integrator, [&](const char*, auto& v) { f(v); });
  };
  SoilIndex& soil = s.soilList;
  const std::size_t n = p.owned;
  carried([&](auto& v) { v.resize(n); }); // the halo goes
  soilCarried([&](auto& v) { v.resize(soil.owned); });
  sendTo_.resize(static_cast<std::size_t>(bytes_.ranks()));
  sent_ = selectLeavers<Dim>(destinations, owner, p.position.data(), n, me, sendTo_, keep_, moved);

  bytes_.exchange([&](int r) {
    const auto& items = sendTo_[static_cast<std::size_t>(r)];
    carried([&](auto& v) { packItems(v, items, bytes_.send); });
  });
  std::size_t soilBytes = 0;
  soilCarried([&](auto& v) { soilBytes += sizeof(v[0]); });
  if (soilBytes > 0) { // the same on every rank: the case's integrator and soil
    soilSendTo_.resize(sendTo_.size());
    for (std::size_t r = 0; r < sendTo_.size(); ++r) {
      soilSendTo_[r].clear();
      for (const std::uint32_t i : sendTo_[r])
        if (p.role[i] == Role::Soil) soilSendTo_[r].push_back(soil.rank[i]);
    }
    soilBytes_.exchange([&](int r) {
      const auto& items = soilSendTo_[static_cast<std::size_t>(r)];
      soilCarried([&](auto& v) { packItems(v, items, soilBytes_.send); });
    });
    std::size_t soilKept = 0;
    soilCarried([&](auto& v) {
      std::size_t to = 0;
      for (std::size_t k = 0; k < soil.owned; ++k)
        if (keep_[soil.particle[k]]) v[to++] = v[k];
      soilKept = to;
    });
    const std::size_t soilTotal = soilKept + soilBytes_.recv.size() / soilBytes;
    soilCarried([&](auto& v) { v.resize(soilTotal); });
    unpackAppended(soilBytes_, soilBytes, soilKept, soilCarried);
  }

  // The staying particles close ranks, in their order.
  std::size_t kept = n;
  if (sent_ > 0) {
    carried([&](auto& v) {
      std::size_t to = 0;
      for (std::size_t i = 0; i < n; ++i)
        if (keep_[i]) v[to++] = v[i];
    });
    kept = n - sent_;
  }
  std::size_t bytesPerItem = 0;
  carried([&](auto& v) { bytesPerItem += sizeof(v[0]); });
  received_ = bytes_.recv.size() / bytesPerItem;
  const std::size_t total = kept + received_;
  carried([&](auto& v) { v.resize(total); });
  unpackAppended(bytes_, bytesPerItem, kept, carried);
  p.owned = total;
  const bool withSoil = s.soil;
  if (withSoil) soil.build(p.role, total); // kept and received soil, as the arrays have it
  if (received_ == 0) return;
  // Kept and received are each in the serial order; merged by the cell of the last sort (a
  // cell is one rank's), they are in it together. The window's index orders cells as the
  // grid's does, over the window's cells alone.
  localKey_.resize(total);
  for (std::size_t k = 0; k < total; ++k) {
    localKey_[k] = window.localCell(key[k]);
    if (localKey_[k] == CellList<Dim>::kNoCell)
      throw RunError("particle id " + std::to_string(p.id[k]) +
                     " was sorted at the last step in a cell outside this rank's window (it "
                     "moved more than a cell in a step)");
  }
  stableOrderByKey(localKey_, window.cellCount(), count_, order_);
  forEachCarriedField<Dim>(p, s, wallAccel, integrator,
                           [&](const char*, auto& v) { reorder_.permute(v, order_); });
  if (withSoil) {
    soil.orderAfterMove(order_, p.role, soilOrder_);
    soilCarried([&](auto& v) { soilReorder_.permute(v, soilOrder_); });
    soil.build(p.role, total);
  }
  keyScratch_.resize(total);
  for (std::size_t k = 0; k < total; ++k)
    keyScratch_[k] = key[order_[k]];
  key.swap(keyScratch_);
}

template std::size_t selectLeavers<2>(const CellList<2>&, const std::vector<int>&, const Vec<2>*,
                                      std::size_t, int, std::vector<std::vector<std::uint32_t>>&,
                                      std::vector<std::uint8_t>&,
                                      const std::vector<std::uint32_t>*);
template std::size_t selectLeavers<3>(const CellList<3>&, const std::vector<int>&, const Vec<3>*,
                                      std::size_t, int, std::vector<std::vector<std::uint32_t>>&,
                                      std::vector<std::uint8_t>&,
                                      const std::vector<std::uint32_t>*);
template class ParticleMigration<2>;
template class ParticleMigration<3>;

} // namespace sph
