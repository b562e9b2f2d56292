#include "parallel/Rebalancing.hpp"

#include "parallel/CellOwners.hpp"
#include "parallel/CellPartition.hpp"
#include "parallel/DecompositionSummary.hpp"
#include "parallel/OccupiedCells.hpp"
#include "parallel/RankReductions.hpp"

#include <gtest/gtest.h>

namespace sph {
namespace {

DecomposeSettings balanced(long interval, double threshold) {
  DecomposeSettings s;
  s.numberOfSubdomains = 2;
  s.rebalance = true;
  s.balanceInterval = interval;
  s.balanceThreshold = threshold;
  return s;
}

TEST(Rebalancing, ChecksEveryIntervalStepsOnlyWithABalanceBlock) {
  const DecomposeSettings s = balanced(50, 1.1);
  EXPECT_FALSE(balanceCheckDue(s, 0)); // the start: the decomposition's partition
  EXPECT_FALSE(balanceCheckDue(s, 49));
  EXPECT_TRUE(balanceCheckDue(s, 50));
  EXPECT_FALSE(balanceCheckDue(s, 51));
  EXPECT_TRUE(balanceCheckDue(s, 150)); // counted from the case's start, restarts included
  DecomposeSettings off = s;
  off.rebalance = false; // no balance { }: never
  EXPECT_FALSE(balanceCheckDue(off, 50));
}

TEST(Rebalancing, RepartitionsAboveTheThresholdOnly) {
  const DecomposeSettings s = balanced(10, 1.1);
  // Ranks of weight 12 and 8: the largest over the mean 12 / 10.
  const double imbalance = imbalanceOf(12.0, 20.0, 2);
  EXPECT_DOUBLE_EQ(imbalance, 1.2);
  EXPECT_TRUE(exceedsBalanceThreshold(imbalance, s));
  EXPECT_FALSE(exceedsBalanceThreshold(imbalanceOf(11.0, 20.0, 2), s)); // 1.1: not above
  EXPECT_FALSE(exceedsBalanceThreshold(imbalanceOf(0.0, 0.0, 2), s));   // no particle: 1
  EXPECT_FALSE(exceedsBalanceThreshold(1.0, balanced(10, 1.0)));        // perfect: never
}

// On one rank the check finds no imbalance and keeps the map.
TEST(Rebalancing, OneRankIsBalanced) {
  CellList<2> grid;
  grid.setup(Vec<2>(0, 0), Vec<2>(4, 2), 1.0);
  WindowOwners<2> owners;
  Rebalancing<2> rebalancing(balanced(1, 1.0));
  // The run's cell list of the last sort: two particles in one cell, one in another.
  const std::vector<Vec<2>> x{Vec<2>(0.5, 0.5), Vec<2>(0.6, 0.5), Vec<2>(2.5, 1.5)};
  CellList<2> sorted = grid;
  std::vector<std::uint32_t> order;
  ASSERT_EQ(sorted.build(x, x.size(), order), x.size());
  ASSERT_EQ(order, (std::vector<std::uint32_t>{0, 1, 2}));
  std::vector<std::uint32_t> cells;
  for (const Vec<2>& xi : x)
    cells.push_back(grid.globalCellOf(xi));
  const std::vector<Role> role{Role::Water, Role::Wall, Role::Water};
  const BalanceCheck c = rebalancing.check(grid, sorted, cells, role, owners);
  EXPECT_FALSE(c.rebalanced);
  EXPECT_DOUBLE_EQ(c.before, 1.0);
  EXPECT_TRUE(owners.owner.empty()); // no new map
  EXPECT_EQ(rebalancing.checks(), 1);
  EXPECT_EQ(rebalancing.rebalances(), 0);
}

// The map's rebuild from the ranks' cells and owners is the decomposition's map of the same
// partition (here one rank passes every cell).
TEST(Rebalancing, RebuiltOwnersAreThePartitionsMap) {
  CellList<2> grid;
  grid.setup(Vec<2>(0, 0), Vec<2>(8, 2), 1.0);
  std::vector<std::uint32_t> cellOfParticle;
  std::vector<Role> role;
  for (std::uint32_t c = 0; c < grid.cellCount(); c += 3) {
    cellOfParticle.push_back(c);
    role.push_back(c % 2 ? Role::Water : Role::Wall);
  }
  KindWeights weights;
  weights.byRole = {1.0, 1.3, 0.3};
  const OccupiedCells<2> cells = occupiedCellsOf<2>(grid, cellOfParticle, role, weights);
  const std::vector<int> part =
      partitionCellsOverRanks<2>(cells, 2, PartitionMethod::RecursiveCoordinateBisection);
  ASSERT_EQ(part.size(), cells.cell.size());
  double weight[2] = {0, 0};
  for (std::size_t k = 0; k < part.size(); ++k) {
    ASSERT_TRUE(part[k] == 0 || part[k] == 1);
    weight[part[k]] += cells.weight[k];
  }
  EXPECT_GT(weight[0], 0.0);
  EXPECT_GT(weight[1], 0.0);
  EXPECT_EQ(cellOwnersOfRanks<2>(grid, cells.cell, part),
            cellOwnersOfPartition<2>(grid, cells, part));
}

// Run on two ranks by tests/cases/parallelSolve.sh (mpirun -np 2 parallelTests
// --gtest_filter='TwoRanks*'); skipped on one. Rank 0's particles in x = 1, 2, 3, rank 1's in
// x = 4 (a row of 12 cells): 3 to 1, a rebalance. Its map owns the cells within two rings of
// the occupied ones (the particles may have left them by a cell since the sort: CellOwners.hpp,
// kOwnerMarginRings + 1), x up to 6, and no cell beyond: in each rank's window (WindowOwners.hpp).
TEST(TwoRanksRebalancing, ARebalancesMapOwnsTwoRingsAroundTheCells) {
  if (worldRanks() != 2) GTEST_SKIP() << "needs 2 ranks";
  CellList<2> grid;
  grid.setup(Vec<2>(0, 0), Vec<2>(12, 1), 1.0); // 14 x 3 cells with the padding
  const auto cell = [](int x, int y) { return static_cast<std::uint32_t>(x + 14 * y); };
  std::vector<Vec<2>> x; // at the cells' centres, y = 1
  if (worldRank() == 0)
    x = {Vec<2>(0.5, 0.5), Vec<2>(1.5, 0.5), Vec<2>(2.5, 0.5)};
  else
    x = {Vec<2>(3.5, 0.5)};
  std::vector<std::uint32_t> cellOfParticle;
  for (const Vec<2>& xi : x)
    cellOfParticle.push_back(grid.globalCellOf(xi));
  ASSERT_EQ(cellOfParticle.front(), worldRank() == 0 ? cell(1, 1) : cell(4, 1));
  CellList<2> sorted = grid; // the run's cells of the last sort: the whole grid here
  std::vector<std::uint32_t> order;
  ASSERT_EQ(sorted.build(x, x.size(), order), x.size());
  const std::vector<Role> role(cellOfParticle.size(), Role::Water);
  Rebalancing<2> rebalancing(balanced(50, 1.05));
  WindowOwners<2> owners;
  const BalanceCheck c = rebalancing.check(grid, sorted, cellOfParticle, role, owners);
  ASSERT_TRUE(c.rebalanced);
  EXPECT_DOUBLE_EQ(c.before, 1.5);
  ASSERT_EQ(owners.owner.size(), owners.window.cellCount());
  ASSERT_GT(owners.window.cellCount(), 0u);
  for (std::uint32_t k = 0; k < owners.window.cellCount(); ++k) {
    const int gx = static_cast<int>(owners.window.globalCell(k) % 14);
    EXPECT_EQ(owners.owner[k] >= 0, gx <= 6) << gx;
  }
  // Every particle's cell has its owner for the migration that follows.
  for (const std::uint32_t g : cellOfParticle) {
    const std::uint32_t k = owners.destinations.localCell(g);
    ASSERT_NE(k, CellList<2>::kNoCell);
    EXPECT_GE(owners.destinationOwner[k], 0);
  }
}

} // namespace
} // namespace sph
