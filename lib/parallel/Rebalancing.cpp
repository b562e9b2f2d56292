#include "parallel/Rebalancing.hpp"

#include "parallel/CellOwners.hpp"
#include "parallel/CellPartition.hpp"
#include "parallel/DecompositionSummary.hpp"
#include "parallel/OccupiedCells.hpp"
#include "parallel/RankReductions.hpp"
#include "parallel/WallsBesideFluid.hpp"
#include "parallel/WindowOwners.hpp"

#include <algorithm>

namespace sph {

bool balanceCheckDue(const DecomposeSettings& s, long step) {
  return s.rebalance && step > 0 && step % s.balanceInterval == 0;
}

bool exceedsBalanceThreshold(double imbalance, const DecomposeSettings& s) {
  return imbalance > s.balanceThreshold;
}

namespace {
/// max / mean of weights by rank.
double imbalanceOfRanks(const std::vector<double>& weight) {
  double total = 0.0;
  for (const double w : weight)
    total += w;
  return imbalanceOf(*std::max_element(weight.begin(), weight.end()), total, weight.size());
}
} // namespace

template <int Dim>
BalanceCheck Rebalancing<Dim>::check(const CellList<Dim>& grid, const CellList<Dim>& sorted,
                                     const std::vector<std::uint32_t>& cellOfParticle,
                                     const std::vector<Role>& role, WindowOwners<Dim>& owners) {
  const int ranks = worldRanks(), me = worldRank();
  // Every rank's weight, in one reduction: each fills its own slot.
  std::vector<double> weight(static_cast<std::size_t>(ranks), 0.0);
  fluidNearOwned<Dim>(sorted, role, cellOfParticle, fluidBefore_, fluidNear_);
  for (std::size_t i = 0; i < cellOfParticle.size(); ++i)
    weight[static_cast<std::size_t>(me)] += settings_.weights.of(role[i], fluidNear_[i] != 0);
  BalanceCheck result;
  result.before = result.after = imbalanceOfRanks(sumOverRanks(weight));
  ++checks_;
  imbalanceSum_ += result.before;
  largestImbalance_ = std::max(largestImbalance_, result.before);
  if (!exceedsBalanceThreshold(result.before, settings_)) return result;

  const OccupiedCells<Dim> cells =
      occupiedCellsOf<Dim>(grid, cellOfParticle, role, settings_.weights, &fluidNear_);
  // Zoltan can fail on one rank alone (its results checked here): every rank stops before
  // the owner map's gather, where the others would wait for it.
  std::vector<int> part;
  stopEveryRankIfAnyFails(
      [&] { part = partitionCellsOverRanks<Dim>(cells, ranks, settings_.method); },
      "another rank's rebalance failed");
  std::fill(weight.begin(), weight.end(), 0.0);
  for (std::size_t k = 0; k < part.size(); ++k)
    weight[static_cast<std::size_t>(part[k])] += cells.weight[k];
  result.after = imbalanceOfRanks(sumOverRanks(weight));
  // The particles have moved up to a cell from these cells since the sort: one ring more, so
  // that every particle's 3^Dim block is owned (CellOwners.hpp, kOwnerMarginRings).
  // The particles lie in the cells of sorted's window: their destinations.
  owners = windowOwnersOfRanks<Dim>(grid, cells.cell, part, kOwnerMarginRings + 1,
                                    boxOfWindow<Dim>(sorted));
  result.rebalanced = true;
  ++rebalances_;
  return result;
}

template class Rebalancing<2>;
template class Rebalancing<3>;

} // namespace sph
