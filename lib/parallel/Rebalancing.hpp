#pragma once
// The rebalancing of a parallel run (share/docs/parallel.md, "Rebalancing"): every
// decomposeParDict balance.interval steps, at the re-sort, the ranks compare their weights
// (their particles' kind weights, as OccupiedCells weighs a cell: a wall by whether its cell's
// block holds fluid, which a rank reads from its halo, WallsBesideFluid); when the largest over the
// mean exceeds balance.threshold, Zoltan partitions the occupied cells anew on all ranks at
// once (each passing the cells it holds) and each rank builds its part of the new owner map
// (WindowOwners.hpp); the migration that follows moves the particles. No result depends on the
// partition.
#include "neighbours/CellList.hpp"
#include "parallel/DecomposeSettings.hpp"
#include "parallel/WindowOwners.hpp"

#include <cstdint>
#include <vector>

namespace sph {

/// Whether the ranks compare their weights at the start of `step` (the case's step count):
/// balance { } given and step a positive multiple of its interval.
bool balanceCheckDue(const DecomposeSettings& s, long step);

/// Whether an imbalance (the largest weight over the mean) calls for a new partition: above
/// balance.threshold.
bool exceedsBalanceThreshold(double imbalance, const DecomposeSettings& s);

/// A check's outcome: the imbalance it found and, when it repartitioned, the new partition's
/// (its cells' weights as they were at the check).
struct BalanceCheck {
  bool rebalanced = false;
  double before = 1.0, after = 1.0;
};

template <int Dim>
class Rebalancing {
public:
  explicit Rebalancing(const DecomposeSettings& settings) : settings_(settings) {}

  const DecomposeSettings& settings() const { return settings_; }

  /// A check: reduces the ranks' weights and, above the threshold, sets `owners` to this rank's
  /// part of the map of a new partition (WindowOwners.hpp), its destinations sorted's window.
  /// grid: the whole grid; sorted: the run's cell list of the last sort, with its halo;
  /// cellOfParticle: this rank's owned particles, by the grid's index of their cell at that
  /// sort (a cell one rank's); role: of its owned and halo particles. Collective.
  BalanceCheck check(const CellList<Dim>& grid, const CellList<Dim>& sorted,
                     const std::vector<std::uint32_t>& cellOfParticle,
                     const std::vector<Role>& role, WindowOwners<Dim>& owners);

  long checks() const { return checks_; }
  long rebalances() const { return rebalances_; }
  /// The imbalance the checks found (before any rebalance they made): mean and largest.
  double meanImbalance() const { return checks_ > 0 ? imbalanceSum_ / double(checks_) : 1.0; }
  double largestImbalance() const { return largestImbalance_; }

private:
  DecomposeSettings settings_;
  // Per particle, kept between checks: the fluid counted before it, whether its block holds fluid.
  std::vector<std::uint32_t> fluidBefore_;
  std::vector<std::uint8_t> fluidNear_;
  long checks_ = 0, rebalances_ = 0;
  double imbalanceSum_ = 0.0, largestImbalance_ = 1.0;
};

extern template class Rebalancing<2>;
extern template class Rebalancing<3>;

} // namespace sph
