#include "parallel/FirstRankGather.hpp"

#include "parallel/FieldPacking.hpp"
#include "parallel/ParticleMigration.hpp"

#include <numeric>

namespace sph {

template <int Dim>
const ParticleSet<Dim>& FirstRankGather<Dim>::gather(const ParticleSet<Dim>& p,
                                                     const std::vector<std::uint32_t>& key,
                                                     std::size_t keyCount) {
  ownedItems_.resize(p.owned);
  std::iota(ownedItems_.begin(), ownedItems_.end(), 0u);
  bytes_.exchange([&](int r) {
    if (r != 0) return;
    p.forEachField([&](const char*, auto& v) { packItems(v, ownedItems_, bytes_.send); });
    packItems(key, ownedItems_, bytes_.send);
  });
  std::size_t bytesPerItem = sizeof(std::uint32_t);
  p.forEachField([&](const char*, auto& v) { bytesPerItem += sizeof(v[0]); });
  const std::size_t total = bytes_.recv.size() / bytesPerItem;
  all_.materialNames = p.materialNames;
  all_.resize(total);
  all_.owned = total;
  key_.resize(total);
  const char* from = bytes_.recv.data();
  std::size_t at = 0;
  for (int r = 0; r < bytes_.ranks(); ++r) {
    const std::size_t n = bytes_.receivedFrom(r) / bytesPerItem;
    all_.forEachField([&](const char*, auto& v) { from = unpackRange(from, n, at, v); });
    from = unpackRange(from, n, at, key_);
    at += n;
  }
  if (total > 0) {
    stableOrderByKey(key_, keyCount, count_, order_);
    reorder_.apply(all_, order_);
  }
  return all_;
}

template class FirstRankGather<2>;
template class FirstRankGather<3>;

} // namespace sph
