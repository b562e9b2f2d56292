#pragma once
// What a partition's halo costs a parallel run, counted without running it (sphDecompose
// -report, share/docs/parallel.md "Beyond one machine"): per rank, the halo copies it sends
// and receives and the ranks it sends to, selected by selectHalo (HaloExchange.hpp) over the
// cell owners the run builds from the same partition (cellOwnersOfPartition), so that the
// counts are those of every halo exchange of the run's first step.
#include "neighbours/CellList.hpp"

#include <cstddef>
#include <vector>

namespace sph {

struct RankHalo {
  std::size_t owned = 0;    // the rank's particles
  std::size_t sent = 0;     // halo copies it sends, one per particle and destination
  std::size_t received = 0; // halo copies it holds
  int destinations = 0;     // ranks it sends to: its messages in one exchange
  int sources = 0;          // ranks it receives from
};

/// Per rank of [0, parts): position and ownerOfParticle per particle, cellOwner per cell of
/// grid (a rank or -1, as cellOwnersOfPartition gives it: every cell within a ring of a
/// particle's owned).
template <int Dim>
std::vector<RankHalo> haloOfPartition(const CellList<Dim>& grid, const std::vector<int>& cellOwner,
                                      const std::vector<Vec<Dim>>& position,
                                      const std::vector<int>& ownerOfParticle, int parts);

/// The ranks' halo in figures: per rank maxima and means, over the ranks that own particles
/// where a mean or a fraction needs them.
struct HaloSummary {
  std::size_t ranks = 0, emptyRanks = 0;
  std::size_t maxCopies = 0;     // the most halo copies a rank holds
  double meanCopies = 0.0;       // per rank, all ranks
  double fraction = 0.0;         // all halo copies / all owned particles
  double maxFraction = 0.0;      // the largest of a rank's copies / its owned particles
  std::size_t maxItems = 0;      // the most copies a rank sends or receives in an exchange
  std::size_t totalItems = 0;    // the copies all ranks send in an exchange
  int maxDestinations = 0;       // the most ranks a rank sends to
  double meanDestinations = 0.0; // per rank, all ranks
};

HaloSummary summariseHalo(const std::vector<RankHalo>& ranks);

extern template std::vector<RankHalo> haloOfPartition<2>(const CellList<2>&,
                                                         const std::vector<int>&,
                                                         const std::vector<Vec<2>>&,
                                                         const std::vector<int>&, int);
extern template std::vector<RankHalo> haloOfPartition<3>(const CellList<3>&,
                                                         const std::vector<int>&,
                                                         const std::vector<Vec<3>>&,
                                                         const std::vector<int>&, int);

} // namespace sph
