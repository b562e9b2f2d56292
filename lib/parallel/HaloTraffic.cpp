#include "parallel/HaloTraffic.hpp"

#include "core/Error.hpp"
#include "parallel/HaloExchange.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>

namespace sph {

template <int Dim>
std::vector<RankHalo> haloOfPartition(const CellList<Dim>& grid, const std::vector<int>& cellOwner,
                                      const std::vector<Vec<Dim>>& position,
                                      const std::vector<int>& ownerOfParticle, int parts) {
  const std::size_t n = position.size();
  if (ownerOfParticle.size() != n || cellOwner.size() != grid.cellCount())
    throw RunError("haloOfPartition: the owners do not match the particles and the grid");
  // Each rank's particles sorted by cell, a cell's in index order: the order of the run's
  // sort (Simulation::sortByCell), in which selectHalo lists them.
  std::vector<std::uint32_t> cellOf(n);
  for (std::size_t i = 0; i < n; ++i)
    cellOf[i] = grid.cellOf(position[i]);
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const int ra = ownerOfParticle[a], rb = ownerOfParticle[b];
    return ra != rb ? ra < rb : cellOf[a] < cellOf[b];
  });
  std::vector<Vec<Dim>> sorted(n);
  for (std::size_t k = 0; k < n; ++k)
    sorted[k] = position[order[k]];

  std::vector<RankHalo> ranks(static_cast<std::size_t>(parts));
  for (const int r : ownerOfParticle)
    ++ranks[static_cast<std::size_t>(r)].owned;
  std::vector<std::vector<std::uint32_t>> sendTo(static_cast<std::size_t>(parts));
  std::size_t begin = 0;
  for (int r = 0; r < parts; ++r) {
    RankHalo& me = ranks[static_cast<std::size_t>(r)];
    selectHalo<Dim>(grid, cellOwner, sorted.data() + begin, me.owned, r, sendTo);
    begin += me.owned;
    for (std::size_t s = 0; s < sendTo.size(); ++s) {
      if (sendTo[s].empty()) continue;
      me.sent += sendTo[s].size();
      ++me.destinations;
      ranks[s].received += sendTo[s].size();
      ++ranks[s].sources;
    }
  }
  return ranks;
}

HaloSummary summariseHalo(const std::vector<RankHalo>& ranks) {
  HaloSummary s;
  s.ranks = ranks.size();
  std::size_t copies = 0, owned = 0, destinations = 0;
  for (const RankHalo& r : ranks) {
    s.emptyRanks += r.owned == 0 ? 1 : 0;
    s.maxCopies = std::max(s.maxCopies, r.received);
    copies += r.received;
    owned += r.owned;
    if (r.owned > 0)
      s.maxFraction =
          std::max(s.maxFraction, static_cast<double>(r.received) / static_cast<double>(r.owned));
    s.maxItems = std::max({s.maxItems, r.sent, r.received});
    s.totalItems += r.sent;
    s.maxDestinations = std::max(s.maxDestinations, r.destinations);
    destinations += static_cast<std::size_t>(r.destinations);
  }
  if (!ranks.empty()) {
    s.meanCopies = static_cast<double>(copies) / static_cast<double>(ranks.size());
    s.meanDestinations = static_cast<double>(destinations) / static_cast<double>(ranks.size());
  }
  s.fraction = owned > 0 ? static_cast<double>(copies) / static_cast<double>(owned) : 0.0;
  return s;
}

template std::vector<RankHalo> haloOfPartition<2>(const CellList<2>&, const std::vector<int>&,
                                                  const std::vector<Vec<2>>&,
                                                  const std::vector<int>&, int);
template std::vector<RankHalo> haloOfPartition<3>(const CellList<3>&, const std::vector<int>&,
                                                  const std::vector<Vec<3>>&,
                                                  const std::vector<int>&, int);

} // namespace sph
