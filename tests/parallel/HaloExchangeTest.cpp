#include "parallel/HaloExchange.hpp"

#include "parallel/RankReductions.hpp"
#include "parallel/TwoRankGrid.hpp"

#include <gtest/gtest.h>

namespace sph {
namespace {

// A 2D grid of 4 x 4 inner cells of size 1 over [0, 4]^2 (6 x 6 with the padding ring); rank
// 0 owns x < 2, rank 1 x >= 2 (the cells' column), and one particle sits in each inner cell,
// in the cell order a sort gives.
struct Split : test::TwoRankGrid {
  std::vector<Vec<2>> x;
};

Split split() {
  Split s{test::twoRankGrid(Vec<2>(4, 4)), {}};
  for (int y = 0; y < 4; ++y)
    for (int x = 0; x < 4; ++x)
      s.x.emplace_back(x + 0.5, y + 0.5);
  return s;
}

TEST(HaloExchangeTest, SendsTheParticlesOfCellsNextToAnotherRanksOnceInTheirOrder) {
  Split s = split();
  // Rank 0's particles: columns 0 and 1; only column 1 touches rank 1's cells.
  std::vector<Vec<2>> mine;
  for (const Vec<2>& x : s.x)
    if (x[0] < 2.0) mine.push_back(x);
  std::vector<std::vector<std::uint32_t>> sendTo(2);
  selectHalo<2>(s.grid, s.owner, mine.data(), mine.size(), 0, sendTo);
  EXPECT_TRUE(sendTo[0].empty()); // nothing to itself
  ASSERT_EQ(sendTo[1].size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    EXPECT_DOUBLE_EQ(mine[sendTo[1][k]][0], 1.5);
    if (k > 0) {
      EXPECT_LT(sendTo[1][k - 1], sendTo[1][k]);
    }
  }
}

// The lists from the sort's cell ranges are those from the particles' positions: rank 0's
// particles (x < 2, rows in turn), a second one in three of column 1's cells, sorted by the
// grid itself.
TEST(HaloExchangeTest, TheSortsCellsSelectTheSameHaloAsThePositions) {
  Split s = split();
  std::vector<Vec<2>> x;
  for (const Vec<2>& at : s.x)
    if (at[0] < 2.0) x.push_back(at);
  for (std::size_t k = 3, n = x.size(); k < n; k += 2) // x[k] = (1.5, 0.5 + k / 2)
    x.push_back(x[k] + Vec<2>(0.25, 0.125));
  std::vector<std::uint32_t> order;
  ASSERT_EQ(s.grid.build(x, x.size(), order), x.size());
  std::vector<Vec<2>> sorted;
  for (const std::uint32_t i : order)
    sorted.push_back(x[i]);
  std::vector<std::vector<std::uint32_t>> fromPositions(2), fromCells(2);
  selectHalo<2>(s.grid, s.owner, sorted.data(), sorted.size(), 0, fromPositions);
  selectSortedHalo<2>(s.grid, s.owner, 0, fromCells);
  EXPECT_EQ(fromCells, fromPositions);
  EXPECT_EQ(fromCells[1].size(), 4u + 3u); // column 1's 4 cells, 3 of them with a second
  EXPECT_TRUE(fromCells[0].empty());
}

TEST(HaloExchangeTest, SendsNothingWhenOneRankOwnsEveryCell) {
  Split s = split();
  std::fill(s.owner.begin(), s.owner.end(), 0);
  std::vector<std::vector<std::uint32_t>> sendTo(3);
  selectHalo<2>(s.grid, s.owner, s.x.data(), s.x.size(), 0, sendTo);
  for (const auto& list : sendTo)
    EXPECT_TRUE(list.empty());
}

// On one rank (this test's) an exchange has no other rank to talk to: the particles stay as
// they are, with an empty halo in the cell list.
TEST(HaloExchangeTest, ABuildOnOneRankLeavesTheParticlesAlone) {
  ASSERT_EQ(worldRanks(), 1);
  Split s = split();
  std::fill(s.owner.begin(), s.owner.end(), 0);
  ParticleSet<2> p;
  p.resize(s.x.size());
  p.position = s.x;
  p.owned = p.size();
  std::vector<std::uint32_t> order;
  ASSERT_EQ(s.grid.build(p.position, p.owned, order), p.owned);
  HaloExchange<2> halo;
  halo.build(p, s.grid, s.owner, 0);
  EXPECT_EQ(p.size(), p.owned);
  EXPECT_EQ(halo.received(), 0u);
  EXPECT_EQ(halo.sent(), 0u);
  EXPECT_TRUE(s.grid.hasHalo());
  halo.refresh(p);
  EXPECT_EQ(p.size(), s.x.size());
}

} // namespace
} // namespace sph
