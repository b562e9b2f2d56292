#include "parallel/CellClaims.hpp"

#include "parallel/CellOwners.hpp"
#include "parallel/ParticleMigration.hpp"
#include "parallel/RankReductions.hpp"
#include "parallel/WindowOwners.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#include <climits>

namespace sph {
namespace {

// The grid's index of the cell of coordinates (x, y) (the padding ring's being 0).
std::uint32_t cellAt(const CellList<2>& grid, int x, int y) {
  return static_cast<std::uint32_t>(x + grid.gridDims()[0] * y);
}

// The owner of the grid's cell (x, y) in a rank's window, -2 when the window does not hold it.
int ownerAt(const CellList<2>& window, const std::vector<int>& owner, int x, int y) {
  const std::uint32_t c = window.localCell(cellAt(window, x, y));
  return c == CellList<2>::kNoCell ? -2 : owner[c];
}

// One rank: a particle in the margin's outer ring claims its block's unowned cells, and the
// window grows to the box of the rank's cells and three rings, keeping the owners it had; a
// particle whose block is owned claims nothing.
TEST(CellClaimsTest, AParticleAtTheMarginsEdgeClaimsItsBlockAndTheWindowGrows) {
  if (worldRanks() != 1) GTEST_SKIP() << "one rank";
  CellList<2> grid;
  grid.setup(Vec<2>(0, 0), Vec<2>(20, 3), 1.0); // 22 x 5 cells with the padding
  std::vector<int> whole(grid.cellCount(), -1);
  whole[cellAt(grid, 2, 2)] = 0;
  growCellOwners<2>(grid.gridDims(), whole, kOwnerMarginRings); // (1..3) x (1..3)
  CellList<2> window = rankWindows<2>(grid, whole, 1)[0];
  std::vector<int> owner = ownersInWindow<2>(whole, window);
  EXPECT_EQ(window.dims(), (std::array<int, 2>{7, 5})); // x from 0 (clipped) to 3 + 3

  CellClaims<2> claims;
  claims.collect(window, owner, window.localCell(cellAt(grid, 2, 2)), 0);
  EXPECT_FALSE(claims.pending());
  claims.collect(window, owner, window.localCell(cellAt(grid, 3, 2)), 0);
  ASSERT_TRUE(claims.pending());
  const ClaimRound round = claims.settle(window, owner, 0);
  EXPECT_FALSE(claims.pending());
  EXPECT_EQ(round.claimed, 3u); // (4, 1), (4, 2), (4, 3)
  EXPECT_TRUE(round.grew);
  EXPECT_EQ(window.windowFirst(), (std::array<int, 2>{0, 0}));
  EXPECT_EQ(window.dims(), (std::array<int, 2>{8, 5}));
  ASSERT_EQ(owner.size(), window.cellCount());
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 8; ++x) {
      const bool mine = x >= 1 && y >= 1 && y <= 3 && x <= 4;
      EXPECT_EQ(ownerAt(window, owner, x, y), mine ? 0 : -1) << x << ", " << y;
    }
}

// Run on two ranks by tests/cases/parallelSolve.sh (mpirun -np 2 parallelTests
// --gtest_filter='TwoRanks*'); skipped on one. On a row of 6 cells rank 0 owns x = 1, 2 and
// rank 1 x = 4, 5, 6, the rest no one's: rank 0 claims the block of (2, 1), rank 1 that of
// (4, 1); the column x = 3 that both claim goes to rank 0 on both ranks, the others to their
// claimant, and rank 0's window, grown to x = 6, learns rank 1's cell there from rank 1 (a
// cell outside the window reads -2).
TEST(TwoRanksCellClaims, AContestedCellGoesToTheLowestRank) {
  if (worldRanks() != 2) GTEST_SKIP() << "needs 2 ranks";
  const int me = worldRank();
  CellList<2> grid;
  grid.setup(Vec<2>(0, 0), Vec<2>(6, 1), 1.0); // 8 x 3 cells with the padding
  std::vector<int> whole(grid.cellCount(), -1);
  for (const int x : {1, 2})
    whole[cellAt(grid, x, 1)] = 0;
  for (const int x : {4, 5, 6})
    whole[cellAt(grid, x, 1)] = 1;
  CellList<2> window = rankWindows<2>(grid, whole, 2)[static_cast<std::size_t>(me)];
  std::vector<int> owner = ownersInWindow<2>(whole, window);
  if (me == 0) {
    EXPECT_EQ(ownerAt(window, owner, 6, 1), -2); // x from 0 to 2 + 3
  }

  CellClaims<2> claims;
  claims.collect(window, owner, window.localCell(cellAt(grid, me == 0 ? 2 : 4, 1)), me);
  const ClaimRound round = claims.settle(window, owner, me);
  EXPECT_EQ(round.claimed, 11u);  // 7 cells each, the column x = 3 claimed by both
  EXPECT_EQ(round.grew, me == 0); // rank 1's box keeps x = 4 ... 6 (its window's y is clipped)
  for (const int y : {0, 1, 2}) {
    EXPECT_EQ(ownerAt(window, owner, 3, y), 0) << y;
    EXPECT_EQ(ownerAt(window, owner, 2, y), 0) << y;
    EXPECT_EQ(ownerAt(window, owner, 5, y), 1) << y;
  }
  EXPECT_EQ(ownerAt(window, owner, 6, 1), 1);
  EXPECT_EQ(ownerAt(window, owner, 6, 0), -1);
}

// Two ranks, rank 0's particles in x < 2, rank 1's in 3 < x < 5, the map's margin one ring
// (nothing beyond x = 6): a particle of rank 0 walks half a cell a step to x = 10.2, through
// rank 1's cells into the cells no one owned. Every step (claims, migration, the sort's cells)
// keeps the count, and every particle's cell is its rank's with its block owned; at the end the
// ids and the mass are those of the start, the walker is rank 1's, and rank 1 has claimed the
// 3 x 6 cells of the walker's blocks beyond x = 6.
TEST(TwoRanksCellClaims, AParticleWalkingIntoTheUnownedSpaceKeepsCountIdsAndMassAndClaimsCells) {
  if (worldRanks() != 2) GTEST_SKIP() << "needs 2 ranks";
  const int me = worldRank();
  CellList<2> grid;
  grid.setup(Vec<2>(0, 0), Vec<2>(12, 3), 1.0); // 14 x 5 cells with the padding
  ParticleSet<2> p;
  const std::vector<Vec<2>> mine =
      me == 0 ? std::vector<Vec<2>>{{0.5, 1.5}, {1.5, 1.5}, {1.7, 1.5}, {0.5, 2.5}, {1.5, 2.5}}
              : std::vector<Vec<2>>{{3.5, 1.5}, {4.5, 1.5}, {3.5, 2.5}, {4.5, 2.5}};
  p.resize(mine.size());
  for (std::size_t i = 0; i < mine.size(); ++i) {
    p.position[i] = mine[i];
    p.id[i] = (me == 0 && i == 2) ? 100 : 10 * static_cast<std::uint64_t>(me) + i;
    p.mass[i] = 1.0 + static_cast<double>(p.id[i]);
  }
  p.owned = p.size();
  const long count = sumOverRanks(static_cast<long>(p.owned));
  const auto idSum = [&] {
    long sum = 0;
    for (std::size_t i = 0; i < p.owned; ++i)
      sum += static_cast<long>(p.id[i]);
    return sumOverRanks(sum);
  };
  const auto massSum = [&] {
    double sum = 0.0;
    for (std::size_t i = 0; i < p.owned; ++i)
      sum += p.mass[i];
    return sumOverRanks(std::vector<double>{sum})[0];
  };
  const long ids = idSum();
  const double mass = massSum();

  // The run's map (WindowOwners.hpp), the whole one's part.
  std::vector<std::uint32_t> occupied;
  for (std::size_t i = 0; i < p.owned; ++i)
    occupied.push_back(grid.globalCellOf(p.position[i]));
  std::sort(occupied.begin(), occupied.end());
  occupied.erase(std::unique(occupied.begin(), occupied.end()), occupied.end());
  const std::vector<int> whole =
      cellOwnersOfRanks<2>(grid, occupied, std::vector<int>(occupied.size(), me));
  EXPECT_EQ(whole[cellAt(grid, 6, 2)], 1);
  EXPECT_EQ(whole[cellAt(grid, 7, 2)], -1);
  WindowOwners<2> map = windowOwnersOfRun<2>(grid, p.position, p.owned);
  CellList<2> window = std::move(map.window);
  std::vector<int> owner = std::move(map.owner);
  const CellList<2> wholeWindow = rankWindows<2>(grid, whole, 2)[static_cast<std::size_t>(me)];
  EXPECT_EQ(window.windowFirst(), wholeWindow.windowFirst());
  EXPECT_EQ(window.dims(), wholeWindow.dims());
  EXPECT_EQ(owner, ownersInWindow<2>(whole, wholeWindow));
  IntegratorState<2> s;
  s.resize(p.owned, false);
  std::vector<std::uint32_t> key(p.owned);
  for (std::size_t i = 0; i < p.owned; ++i)
    key[i] = grid.globalCellOf(p.position[i]);
  CellClaims<2> claims;
  ParticleMigration<2> migration;
  std::size_t claimed = 0;
  for (int step = 1; step <= 17; ++step) {
    claims.clear();
    for (std::size_t i = 0; i < p.owned; ++i) {
      if (p.id[i] == 100) p.position[i][0] += 0.5;
      const std::uint32_t cell = grid.globalCellOf(p.position[i]);
      if (cell != key[i]) claims.collect(window, owner, window.localCell(cell), me);
    }
    if (largestOverRanks(claims.pending() ? 1 : 0) == 1)
      claimed += claims.settle(window, owner, me).claimed;
    migration.migrate(p, s, nullptr, IntegratorType::Leapfrog, window, owner, window, me, key);
    ASSERT_EQ(sumOverRanks(static_cast<long>(p.owned)), count) << "step " << step;
    for (std::size_t i = 0; i < p.owned; ++i) {
      key[i] = grid.globalCellOf(p.position[i]); // the sort
      const std::uint32_t c = window.cellOf(p.position[i]);
      EXPECT_EQ(owner[c], me) << "step " << step << ", id " << p.id[i];
      const int cx = static_cast<int>(key[i]) % grid.gridDims()[0],
                cy = static_cast<int>(key[i]) / grid.gridDims()[0];
      for (int y = cy - 1; y <= cy + 1; ++y)
        for (int x = cx - 1; x <= cx + 1; ++x)
          EXPECT_GE(ownerAt(window, owner, x, y), 0) << "step " << step << ": " << x << ", " << y;
    }
  }
  EXPECT_EQ(idSum(), ids);
  EXPECT_EQ(massSum(), mass);
  bool walker = false;
  for (std::size_t i = 0; i < p.owned; ++i)
    walker = walker || p.id[i] == 100;
  EXPECT_EQ(walker, me == 1);
  EXPECT_EQ(claimed, 18u); // x = 7 ... 12, y = 1 ... 3
  if (me == 1) {
    EXPECT_EQ(ownerAt(window, owner, 12, 3), 1);
    EXPECT_EQ(window.windowFirst()[0], 1); // the box from x = 4 to 12, three rings, clipped
    EXPECT_EQ(window.dims()[0], 13);
  }
}

} // namespace
} // namespace sph
