#include "parallel/FirstRankGather.hpp"

#include "parallel/FieldPacking.hpp"
#include "parallel/RankReductions.hpp"

#include <algorithm>
#include <mpi.h>
#include <numeric>

namespace sph {

template <int Dim>
void packSelection(const ParticleSelection<Dim>& s, std::vector<char>& out) {
  out.clear();
  packValue(static_cast<std::uint64_t>(s.regions.size()), out);
  for (const auto& r : s.regions) {
    packValue(r.lo, out);
    packValue(r.hi, out);
    packValue(static_cast<std::uint64_t>(r.materials.size()), out);
    out.insert(out.end(), r.materials.begin(), r.materials.end());
  }
}

template <int Dim>
void unpackSelection(const std::vector<char>& in, ParticleSelection<Dim>& s) {
  const char* from = in.data();
  s.regions.resize(unpackValue<std::uint64_t>(from));
  for (auto& r : s.regions) {
    r.lo = unpackValue<Vec<Dim>>(from);
    r.hi = unpackValue<Vec<Dim>>(from);
    const auto n = unpackValue<std::uint64_t>(from);
    r.materials.assign(from, from + n);
    from += n;
  }
}

template <int Dim>
const ParticleSet<Dim>& FirstRankGather<Dim>::gather(const ParticleSet<Dim>& p,
                                                     const std::vector<std::uint32_t>& key,
                                                     const ParticleSelection<Dim>& selection) {
  // Rank 0's selection to every rank.
  const bool first = worldRank() == 0;
  if (first) packSelection(selection, selectionBytes_);
  unsigned long long size = selectionBytes_.size();
  MPI_Bcast(&size, 1, MPI_UNSIGNED_LONG_LONG, 0, MPI_COMM_WORLD);
  selectionBytes_.resize(size);
  MPI_Bcast(selectionBytes_.data(), static_cast<int>(size), MPI_CHAR, 0, MPI_COMM_WORLD);
  unpackSelection(selectionBytes_, selection_);

  ownedItems_.clear();
  if (selection_.everything()) {
    ownedItems_.resize(p.owned);
    std::iota(ownedItems_.begin(), ownedItems_.end(), 0u);
  } else {
    for (std::size_t i = 0; i < p.owned; ++i)
      if (selection_.contains(p.position[i], p.material[i]))
        ownedItems_.push_back(static_cast<std::uint32_t>(i));
  }
  caseParticles_ = static_cast<std::size_t>(sumOverRanks(static_cast<long>(p.owned)));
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
    // The serial order: by the cell of the last sort, then as received (by rank, each rank's in
    // its order), the stable order the migration's counting sort gives, here by sorting the
    // (cell, place) pairs: rank 0 holds only the gathered particles, not a count a grid cell.
    keyAndPlace_.resize(total);
    for (std::size_t i = 0; i < total; ++i)
      keyAndPlace_[i] = static_cast<std::uint64_t>(key_[i]) << 32 | i;
    std::sort(keyAndPlace_.begin(), keyAndPlace_.end());
    order_.resize(total);
    for (std::size_t k = 0; k < total; ++k)
      order_[k] = static_cast<std::uint32_t>(keyAndPlace_[k]);
    reorder_.apply(all_, order_);
  }
  return all_;
}

template class FirstRankGather<2>;
template class FirstRankGather<3>;
template void packSelection<2>(const ParticleSelection<2>&, std::vector<char>&);
template void packSelection<3>(const ParticleSelection<3>&, std::vector<char>&);
template void unpackSelection<2>(const std::vector<char>&, ParticleSelection<2>&);
template void unpackSelection<3>(const std::vector<char>&, ParticleSelection<3>&);

} // namespace sph
