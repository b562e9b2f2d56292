#pragma once
// What a decomposition gives each subdomain: particles by kind, cells, weight; and the
// imbalance, the largest subdomain's weight over the mean (1: perfect), which the parallel
// solver compares with decomposeParDict's balance threshold (parallel/Rebalancing).
#include "core/ParticleSet.hpp"
#include "parallel/OccupiedCells.hpp"

#include <array>
#include <cstddef>
#include <vector>

namespace sph {

/// The largest of `parts` weights over their mean; 1 when the total is 0 or there is no part.
double imbalanceOf(double largest, double total, std::size_t parts);

struct SubdomainLoad {
  std::array<std::size_t, 3> particlesByRole{}; // water, soil, wall
  std::size_t farWalls = 0;                     // walls with no fluid in their cell's block
  std::size_t cells = 0;
  double weight = 0.0;
  std::size_t particles() const {
    return particlesByRole[0] + particlesByRole[1] + particlesByRole[2];
  }
};

struct DecompositionSummary {
  std::vector<SubdomainLoad> subdomains;
  double totalWeight() const;
  /// The subdomain's share of the total weight (0 for an empty case).
  double share(std::size_t k) const;
  /// max / mean of the subdomains' weights; 1 for an empty case.
  double imbalance() const;
  std::size_t emptySubdomains() const;
};

/// From each particle's subdomain and each occupied cell's (ownerOfCell, parallel to
/// cells.cell): a subdomain's weight is its cells' (what Zoltan balanced).
template <int Dim>
DecompositionSummary summarise(const ParticleSet<Dim>& p, const std::vector<int>& ownerOfParticle,
                               const OccupiedCells<Dim>& cells, const std::vector<int>& ownerOfCell,
                               int parts);

extern template DecompositionSummary summarise<2>(const ParticleSet<2>&, const std::vector<int>&,
                                                  const OccupiedCells<2>&, const std::vector<int>&,
                                                  int);
extern template DecompositionSummary summarise<3>(const ParticleSet<3>&, const std::vector<int>&,
                                                  const OccupiedCells<3>&, const std::vector<int>&,
                                                  int);

} // namespace sph
